// The manifest of the eight lab pages: the router and the home page read it.
import type { LabEntry } from './types.ts';

export const labs: LabEntry[] = [
  {
    id: 'vectors',
    lab: 1,
    title: 'Vectors, matrices, linear systems',
    summary: 'Vector and matrix operations, a 3×3 linear system and barycentric coordinates, checked against gl-matrix.',
    load: () => import('./vectors/page.ts'),
  },
  {
    id: 'line',
    lab: 2,
    title: 'Bresenham line',
    summary: 'Draw a line pixel by pixel with integer Bresenham and compare it with WebGL gl.LINES.',
    load: () => import('./line/page.ts'),
  },
  {
    id: 'polygon',
    lab: 3,
    title: 'Convex polygon',
    summary: 'Click a polygon, get its edge equations, test a point and fill it scanline by scanline.',
    load: () => import('./polygon/page.ts'),
  },
  {
    id: 'body',
    lab: 4,
    title: 'Body from an OBJ file',
    summary: 'Load a body, compute its plane equations and test whether a point is inside it.',
    load: () => import('./body/page.ts'),
  },
  {
    id: 'projection',
    lab: 5,
    title: 'View transformation and projection',
    summary: 'Build T = T1…T5 and P from the eye and the gaze, project a polygon or a body, orbit the eye.',
    load: () => import('./projection/page.ts'),
  },
  {
    id: 'bezier',
    lab: 6,
    title: 'Bezier curves',
    summary: 'Drag control points of a spatial Bezier curve and fly the camera along it around a body.',
    load: () => import('./bezier/page.ts'),
  },
  {
    id: 'shading',
    lab: 7,
    title: 'Shading',
    summary: 'Back-face removal, constant, Gouraud and Phong shading with a z-buffer, beside WebGL.',
    load: () => import('./shading/page.ts'),
  },
  {
    id: 'fractals',
    lab: 8,
    title: 'Fractals',
    summary: 'Explore the Mandelbrot and Julia sets: zoom, pan and pick c, rendered across Web Workers.',
    load: () => import('./fractals/page.ts'),
  },
];

export function findLab(id: string): LabEntry | undefined {
  return labs.find((l) => l.id === id);
}
