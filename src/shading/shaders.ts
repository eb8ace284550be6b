// The shading procedures of section 7.5 as small programs over the one triangle rasterizer
// (src/raster/triangle.ts): a vertex step that writes what is interpolated, a face step, and a
// fragment step that returns the colour. Constant, Gouraud and Phong differ only here.
import { rgba } from '../raster/color.ts';
import { roundHalfUp } from './round.ts';
import type { FragmentProgram } from '../raster/triangle.ts';
import { illuminate, illuminateAt, type Lighting } from './illumination.ts';

/** What the programs read: the body in the scene system with its normals (src/shading/render.ts). */
export interface ShadedBody {
  vertices: Float64Array;
  faces: Uint32Array;
  /** Unit face normals, 3 per face. */
  faceNormals: Float64Array;
  /** Face centres, 3 per face. */
  faceCentres: Float64Array;
  /** Vertex normals by (7.4), normalised, 3 per vertex. */
  vertexNormals: Float64Array;
}

export interface ShaderProgram extends FragmentProgram {
  /**
   * Once per frame, before any face. With `lazy`, values per vertex may be left for `face` to
   * compute for the face's own vertices (the frame then pays only for faces that reach a pixel).
   */
  begin(body: ShadedBody, lighting: Lighting, lazy?: boolean): void;
  /** Once per drawn face, before its vertices and fragments. */
  face(f: number): void;
  /** The varyings of vertex `v` (a corner of the current face) into out[o …]. */
  vertex(v: number, out: Float64Array, o: number): void;
  /**
   * The same varyings for every vertex of the body, `varyings` numbers per vertex (valid after
   * `begin`, and for a lazy frame after `face` for the face's vertices): what the mesh rasterizer
   * reads for faces that need no clipping.
   */
  readonly perVertex: Float64Array;
}

// (roundHalfUp is Math.round, without its unpredictable branch: the same colours)
const pack = (r: number, g: number, b: number): number => rgba(roundHalfUp(r), roundHalfUp(g), roundHalfUp(b));
const I = new Float64Array(3);

/** Constant shading (step 5, 6): one intensity per face from its normal and L from its centre, (7.7). */
export class FlatShader implements ShaderProgram {
  readonly varyings = 0;
  readonly perVertex = new Float64Array(0);
  private body!: ShadedBody;
  private lighting!: Lighting;
  private colour = 0;
  begin(body: ShadedBody, lighting: Lighting): void {
    this.body = body;
    this.lighting = lighting;
  }
  face(f: number): void {
    illuminateAt(I, this.lighting, this.body.faceCentres, 3 * f, this.body.faceNormals, 3 * f);
    this.colour = pack(I[0], I[1], I[2]);
  }
  vertex(): void {}
  fragment(): number {
    return this.colour;
  }
}

/** Gouraud shading (steps 7–9): intensities at the vertices from the (7.4) normals, interpolated. */
export class GouraudShader implements ShaderProgram {
  readonly varyings = 3;
  /** I_r I_g I_b per vertex of the body, computed once per frame (in a lazy frame: of the vertices of faces drawn so far). */
  intensities = new Float64Array(0);
  private body!: ShadedBody;
  private lighting!: Lighting;
  /** In a lazy frame, `frame` marks the vertices lit this frame. */
  private lit = new Uint32Array(0);
  private frame = 0;
  private lazy = false;
  get perVertex(): Float64Array {
    return this.intensities;
  }
  begin(body: ShadedBody, lighting: Lighting, lazy = false): void {
    const n = body.vertices.length / 3;
    if (this.intensities.length !== 3 * n) this.intensities = new Float64Array(3 * n);
    this.body = body;
    this.lighting = lighting;
    this.lazy = lazy;
    if (lazy) {
      if (this.lit.length !== n) {
        this.lit = new Uint32Array(n);
        this.frame = 0;
      }
      if (++this.frame === 0xffffffff) {
        this.lit.fill(0);
        this.frame = 1;
      }
      return;
    }
    for (let i = 0; i < n; i++) this.light(i);
  }
  private light(i: number): void {
    const out = this.intensities;
    illuminateAt(I, this.lighting, this.body.vertices, 3 * i, this.body.vertexNormals, 3 * i);
    out[3 * i] = I[0];
    out[3 * i + 1] = I[1];
    out[3 * i + 2] = I[2];
  }
  face(f: number): void {
    if (!this.lazy) return;
    const faces = this.body.faces,
      lit = this.lit,
      frame = this.frame;
    for (let k = 0; k < 3; k++) {
      const i = faces[3 * f + k];
      if (lit[i] !== frame) {
        lit[i] = frame;
        this.light(i);
      }
    }
  }
  vertex(v: number, out: Float64Array, o: number): void {
    out[o] = this.intensities[3 * v];
    out[o + 1] = this.intensities[3 * v + 1];
    out[o + 2] = this.intensities[3 * v + 2];
  }
  fragment(v: Float64Array): number {
    return pack(v[0], v[1], v[2]);
  }
}

/** Phong shading: the (7.4) normals and the position interpolated, the model evaluated per pixel. */
export class PhongShader implements ShaderProgram {
  readonly varyings = 6;
  /** The vertex normal and position per vertex (what `vertex` writes), once per frame. */
  perVertex = new Float64Array(0);
  private body!: ShadedBody;
  private lighting!: Lighting;
  begin(body: ShadedBody, lighting: Lighting): void {
    this.body = body;
    this.lighting = lighting;
    const n = body.vertices.length / 3;
    if (this.perVertex.length !== 6 * n) this.perVertex = new Float64Array(6 * n);
    for (let v = 0; v < n; v++) this.vertex(v, this.perVertex, 6 * v);
  }
  face(): void {}
  vertex(v: number, out: Float64Array, o: number): void {
    const n = this.body.vertexNormals,
      p = this.body.vertices;
    out[o] = n[3 * v];
    out[o + 1] = n[3 * v + 1];
    out[o + 2] = n[3 * v + 2];
    out[o + 3] = p[3 * v];
    out[o + 4] = p[3 * v + 1];
    out[o + 5] = p[3 * v + 2];
  }
  fragment(v: Float64Array): number {
    let nx = v[0],
      ny = v[1],
      nz = v[2];
    const l = Math.sqrt(nx * nx + ny * ny + nz * nz);
    if (l > 0) {
      nx /= l;
      ny /= l;
      nz /= l;
    } // the interpolated normal is shorter than 1
    illuminate(I, this.lighting, v[3], v[4], v[5], nx, ny, nz);
    return pack(I[0], I[1], I[2]);
  }
}
