// The contract between the page (site/src/sections, site/src/state) and the views.
// Views are pure displays of (scene, solution); the only way they change anything is by
// proposing a value through `propose`, which goes through the same validated setter a
// number field uses. Views never compute intersection math themselves.

export interface V3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** Paths a view may propose a new value for (the draggable things). */
export type HandlePath =
  | 'ray.origin'
  | 'ray.direction'
  | 'plane.point'
  | 'plane.normal'
  | 'sphere.center'
  | 'sphere.radius'
  | 'tProbe';

/** What a view proposes; the store validates it and may refuse (then nothing changes). */
export type Propose = (path: HandlePath, value: V3 | number) => void;

/** Which section's 3D view: decides which primitive and overlays are drawn. */
export type ViewKind = 'ray' | 'plane' | 'transform' | 'sphere' | 'geometric';

/** A point to draw and label on the ray (computed by the library, passed in by the section). */
export interface Marker {
  readonly t: number;
  readonly point: V3;
  readonly label: string; // 'hit' | 'entry' | 'exit' | 'probe' | …, plain text, never HTML
  readonly kind: 'hit' | 'root' | 'probe' | 'miss';
  readonly normal?: V3; // unit normal to draw at the point, if any (on a 'miss' marker: drawn as a wrong normal)
}

/** Everything a 3D view needs, all already computed. */
export interface ViewModel {
  readonly kind: ViewKind;
  readonly origin: V3;
  readonly direction: V3;
  readonly tMin: number;
  readonly tMax: number; // may be Infinity: draw to the view's far extent
  readonly plane?: { readonly point: V3; readonly normal: V3 };
  /** The plane is always in world space. */
  /** Sphere, or an ellipsoid when `matrix` is set (column-major object-to-world 4×4, sphere in object space). */
  readonly sphere?: { readonly center: V3; readonly radius: number };
  readonly matrix?: readonly number[];
  readonly markers: readonly Marker[];
  /** The case the scene is in (for highlight colour / caption), e.g. 'hit', 'parallel'. */
  readonly caseName: string;
  /** Plain-text caption for the case (e.g. 'Origin inside: the hit is t₁'); defaults to caseName. */
  readonly caseLabel?: string;
  /**
   * Geometric view only: closest point of the ray to C at t = tca, and the half-chord in units
   * of t (the roots are tca ± halfChord; null when the ray misses).
   */
  readonly geometric?: {
    readonly tca: number;
    readonly closest: V3;
    readonly halfChord: number | null;
  };
}

/** A mark on the t number line (TLine): a root, hit, probe or a miss's value (NaN is listed off the line). */
export interface TMark {
  readonly t: number;
  readonly label: string;
  readonly kind: Marker['kind'];
}
