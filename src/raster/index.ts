export { Framebuffer } from './framebuffer.ts';
export * from './color.ts';
export { diffFramebuffers, type DiffResult } from './diff.ts';
export { encodePng, zlibStore } from './png.ts';
export { bresenham, drawLine } from './line.ts';
