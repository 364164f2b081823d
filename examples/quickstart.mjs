import { intersectRayPlane, intersectRaySphere } from 'rayhit';

const ray = { origin: { x: 0, y: 1, z: -5 }, direction: { x: 0, y: 0, z: 1 } };

const ball = intersectRaySphere(ray, { center: { x: 0, y: 1, z: 0 }, radius: 2 });
console.log(ball); // { hit: true, t: 3, point: { x: 0, y: 1, z: -2 }, normal: { x: 0, y: 0, z: -1 }, frontFace: true }

const floor = intersectRayPlane(ray, { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 1, z: 0 } });
console.log(floor); // { hit: false, reason: 'parallel' }

// A closed range [tMin, tMax]: the far side of the ball from inside it.
const inside = { origin: { x: 0, y: 1, z: 0 }, direction: { x: 0, y: 0, z: 1 } };
console.log(
  intersectRaySphere(inside, { center: { x: 0, y: 1, z: 0 }, radius: 2 }, { tMin: 1e-9 }).t,
); // 2
