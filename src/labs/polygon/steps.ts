// Lab 3's two walks, where the page takes them from: the scanline fill scanline by scanline (3.4,
// steps 8–15 of 3.6; walk.ts, on the kit's step-through controls under the fill, its step in the
// link as `step`) and the point test edge by edge (3.3; point-test-ui.ts, its step as `tstep`).
// One walk runs at a time: starting one leaves the other (page.ts). What they compute is the
// core's (src/raster/polygon-trace.ts); their words are walk.ts's and point-test.ts's.
export { scanlineWalk, type Walk } from './walk.ts';
export { pointTestWalk } from './point-test-ui.ts';
