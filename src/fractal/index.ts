// Lab 8 core: the assignment's escape-time procedure, the fast kernel, palettes, tiles.
export * from './view.ts';
export * from './escape.ts';
export * from './palette.ts';
export * from './tiles.ts';
