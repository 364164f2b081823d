// What engines.e2e.ts bundles for the browser: the pure code that turns a scene into every
// number and line of TeX the page shows (the library and the derivations; no DOM, no three.js).
export * as lib from 'rayhit';
export { rayDerivation } from '../src/derivation/ray';
export { planeDerivation } from '../src/derivation/plane';
export { sphereDerivation } from '../src/derivation/sphere';
export { transformDerivation } from '../src/derivation/transform';
export { geometricDerivation } from '../src/derivation/geometric';
export { precisionScene } from '../src/state/precision';
export { precisionTable } from '../src/derivation/precision';
export * as oracle from '../../vectors/oracle';
