// Lab 8's walk, where the page takes it from: the escape procedure of 8.3 for one pixel, z_0 … z_i
// one per step (orbit.ts, with its overlay orbit-draw.ts, its table orbit-table.ts and its words
// orbit-text.ts); the orbit itself is the core's (src/fractal/orbit-trace.ts).
export { orbitSteps } from './orbit.ts';
