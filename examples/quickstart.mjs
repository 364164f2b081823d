import { intersectRayPlane, intersectRaySphere } from 'rayhit';

const ray = { origin: { x: 0, y: 1, z: -5 }, direction: { x: 0, y: 0, z: 1 } };
const ball = { center: { x: 0, y: 1, z: 0 }, radius: 2 };
const floor = { point: { x: 0, y: 0, z: 0 }, normal: { x: 0, y: 1, z: 0 } };

console.log(intersectRaySphere(ray, ball)); // { hit: true, t: 3, point: { x: 0, y: 1, z: -2 }, normal: { x: 0, y: 0, z: -1 }, frontFace: true }
console.log(intersectRayPlane(ray, floor)); // { hit: false, reason: 'parallel' }

// A closed range [tMin, tMax]: from the ball's centre, the far side is the hit.
const inside = { origin: { x: 0, y: 1, z: 0 }, direction: { x: 0, y: 0, z: 1 } };
console.log(intersectRaySphere(inside, ball, { tMin: 1e-9 }).t); // 2
