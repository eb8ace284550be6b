// Lab 7's scene: the shading modes, a body with what shading needs of it, the options of a frame
// and its statistics (the pipeline itself is src/shading/render.ts).
import { viewTransform } from '../view/transform.ts';
import type { Viewport } from '../view/viewport.ts';
import type { Body } from '../geometry/body.ts';
import type { BackFaceCounts, BackFaceTest } from '../view/backface.ts';
import { faceNormals, faceCentres, vertexNormals } from './normals.ts';
import type { ShadedBody } from './shaders.ts';
import type { Lighting } from './illumination.ts';

export type ShadingMode = 'wire' | 'flat' | 'gouraud' | 'phong';
export const SHADING_MODES: readonly ShadingMode[] = ['wire', 'flat', 'gouraud', 'phong'];

export interface SceneBody extends ShadedBody {
  planes: Float64Array;
  /** The body itself (its unique edges draw the wireframe). */
  body: Body;
}

/** The body (placed into [−1, 1] already) with its unit face normals, centres and (7.4) vertex normals, once per body. */
export function shadeBody(body: Body): SceneBody {
  const { vertices, faces, planes } = body;
  const fn = faceNormals(planes);
  return {
    body,
    vertices,
    faces,
    planes,
    faceNormals: fn,
    faceCentres: faceCentres(vertices, faces),
    vertexNormals: vertexNormals(vertices.length / 3, faces, fn),
  };
}

export interface SceneOptions {
  eye: ArrayLike<number>;
  gaze: ArrayLike<number>;
  mode: ShadingMode;
  /** The illumination model's parameters; its `eye` is set to `eye` here. */
  lighting: Lighting;
  /** Which test removes rear faces, or 'off' to draw them all. */
  backFaces: BackFaceTest | 'off';
  zBuffer: boolean;
  perspectiveCorrect: boolean;
  /** Viewport: plane units from the centre to the nearer image edge (src/view/viewport.ts). */
  halfExtent: number;
  background: number;
  wireColor: number;
}

export const DEFAULT_HALF_EXTENT = 2;

/**
 * A light "above and to the right of the eye": the eye moved by H/2 along the eye system's x
 * (right) and y (up) axes (the CLI's default; the page swings its light with src/shading/light-sphere.ts).
 * Falls back to above the eye when the view is undefined.
 */
export function defaultLight(eye: ArrayLike<number>, gaze: ArrayLike<number>): number[] {
  const v = viewTransform(eye, gaze);
  if (!v.ok) return [eye[0], eye[1], eye[2] + 2];
  const T = v.T,
    H = v.H;
  // the eye axes in the scene are the columns of T's rotation part
  return [0, 1, 2].map((i) => eye[i] + H * 0.5 * (T[4 * i] + T[4 * i + 1]));
}

export interface PixelRect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

export type SceneStats =
  | {
      ok: true;
      faces: number;
      /** Rear faces by each test (all three are always run, for the counts). */
      rear: BackFaceCounts;
      /** Faces sent to the rasterizer (or drawn as lines). */
      drawn: number;
      /** Pixels painted by faces (a pixel painted twice counts twice; 0 in wireframe). */
      pixels: number;
      /** Minimax rectangle of the projected body (7.1), or null when it misses the image. */
      minimax: PixelRect | null;
      /** False when some vertex is at or behind the near plane: the rectangle is then the whole image. */
      bounded: boolean;
      H: number;
      near: number;
      viewport: Viewport;
      /** View transformation (row-major, row vectors). */
      T: Float64Array;
      /** 1 per drawn face, 0 per removed one (valid until the next render). */
      visible: Uint8Array;
    }
  | { ok: false; error: string };
