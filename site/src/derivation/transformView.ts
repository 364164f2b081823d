// The ViewModel of section 3, apart from views.ts: the matrix code it needs (the library's
// transform module and the kernels behind it) then loads with that section, not the first screen.
import { mat4TransformPoint } from 'rayhit';
import type { Marker, ViewModel } from '../views/types';
import type { TransformInput } from './transform';
import { UNIT_SPHERE, type TransformDerivation } from './transform';
import { base } from './views';

/** Section 3: the moved plane (in world space) and the ellipsoid (unit sphere + matrix). */
export function transformView(scene: TransformInput, t: TransformDerivation): ViewModel {
  const markers: Marker[] = [];
  const pairs = [
    [t.plane, t.planeNormals, 'plane hit'],
    [t.sphere, t.sphereNormals, 'ellipsoid hit'],
  ] as const;
  for (const [r, normals, label] of pairs) {
    if (!r.hit) continue;
    markers.push({ t: r.t, point: r.point, label, kind: 'hit', normal: r.normal });
    if (normals && normals.angleDeg > 0.01) {
      markers.push({
        t: r.t,
        point: r.point,
        label: 'M·n (wrong)',
        kind: 'miss',
        normal: normals.wrong,
      });
    }
  }
  const worldPlane =
    t.planeNormals !== null
      ? { point: mat4TransformPoint(t.matrix, scene.plane.point), normal: t.planeNormals.right }
      : undefined;
  return {
    ...base(scene, 'transform'),
    ...(worldPlane ? { plane: worldPlane } : {}),
    sphere: UNIT_SPHERE,
    matrix: t.matrix,
    markers,
    caseName: t.plane.hit ? 'hit' : t.plane.reason,
  };
}
