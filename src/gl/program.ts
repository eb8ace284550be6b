// The one WebGL2 helper every renderer stands on: a program compiled and linked with its
// attribute and uniform locations found once, vertex arrays with their buffers, and disposal of
// everything it made. Renderers are created through createRenderer, which returns a value or an
// error (never a throw for the page to catch) and frees the canvas's context when it fails.
import { createGlView, disposeGlView, type GlView } from './glview.ts';

export type GlResult<T> = { ok: true; value: T } | { ok: false; error: string };

export interface ProgramSpec<A extends string, U extends string> {
  vertex: string;
  fragment: string;
  attributes: readonly A[];
  uniforms: readonly U[];
}

/** A linked program: `a[name]` its attribute locations (−1 where the compiler removed one), `u[name]` its uniforms. */
export interface GlProgram<A extends string, U extends string> {
  gl: WebGL2RenderingContext;
  program: WebGLProgram;
  a: Record<A, number>;
  u: Record<U, WebGLUniformLocation | null>;
  use(): void;
  /** A vertex array of this program's attributes; buffers it makes are freed with the program. */
  vertexArray(): VertexArray<A>;
  /** Deletes the program and every vertex array and buffer made from it. */
  dispose(): void;
}

export interface VertexArray<A extends string> {
  vao: WebGLVertexArrayObject;
  /** Uploads `data` for attribute `name` (`size` floats per vertex) into its own buffer, made on first use. */
  attribute(name: A, size: number, data: Float32Array, usage?: number): void;
  /** Uploads `data` into the element (index) buffer of this vertex array. */
  indices(data: Uint32Array, usage?: number): void;
  bind(): void;
}

function compile(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const s = gl.createShader(type);
  if (!s) throw new Error('the WebGL context is lost');
  gl.shaderSource(s, source);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) {
    const log = gl.getShaderInfoLog(s);
    gl.deleteShader(s);
    throw new Error(`shader does not compile: ${log}`);
  }
  return s;
}

/** Compiles and links `spec` (throws on a compile or link error: call it inside createRenderer's build). */
export function linkProgram<A extends string, U extends string>(gl: WebGL2RenderingContext, spec: ProgramSpec<A, U>): GlProgram<A, U> {
  const vs = compile(gl, gl.VERTEX_SHADER, spec.vertex);
  let fs: WebGLShader;
  try {
    fs = compile(gl, gl.FRAGMENT_SHADER, spec.fragment);
  } catch (e) {
    gl.deleteShader(vs);
    throw e;
  }
  const program = gl.createProgram()!;
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    const log = gl.getProgramInfoLog(program);
    gl.deleteProgram(program);
    throw new Error(`program does not link: ${log}`);
  }
  const a = {} as Record<A, number>;
  for (const name of spec.attributes) a[name] = gl.getAttribLocation(program, name);
  const u = {} as Record<U, WebGLUniformLocation | null>;
  for (const name of spec.uniforms) u[name] = gl.getUniformLocation(program, name);
  const vaos: WebGLVertexArrayObject[] = [];
  const buffers: WebGLBuffer[] = [];
  const newBuffer = () => {
    const b = gl.createBuffer()!;
    buffers.push(b);
    return b;
  };
  return {
    gl,
    program,
    a,
    u,
    use: () => gl.useProgram(program),
    vertexArray(): VertexArray<A> {
      const vao = gl.createVertexArray()!;
      vaos.push(vao);
      const own = new Map<A, WebGLBuffer>();
      let elements: WebGLBuffer | null = null;
      return {
        vao,
        bind: () => gl.bindVertexArray(vao),
        attribute(name, size, data, usage = gl.STATIC_DRAW) {
          gl.bindVertexArray(vao);
          let b = own.get(name);
          if (!b) {
            b = newBuffer();
            own.set(name, b);
            gl.bindBuffer(gl.ARRAY_BUFFER, b);
            const loc = a[name];
            if (loc >= 0) {
              gl.enableVertexAttribArray(loc);
              gl.vertexAttribPointer(loc, size, gl.FLOAT, false, 0, 0);
            }
          } else gl.bindBuffer(gl.ARRAY_BUFFER, b);
          gl.bufferData(gl.ARRAY_BUFFER, data, usage);
          gl.bindVertexArray(null);
        },
        indices(data, usage = gl.STATIC_DRAW) {
          gl.bindVertexArray(vao);
          elements ??= newBuffer();
          gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, elements);
          gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, data, usage);
          gl.bindVertexArray(null);
        },
      };
    },
    dispose() {
      for (const b of buffers) gl.deleteBuffer(b);
      for (const v of vaos) gl.deleteVertexArray(v);
      buffers.length = vaos.length = 0;
      gl.deleteProgram(program);
    },
  };
}

/** What every renderer has: the canvas it draws on, and dispose (which also frees the context). */
export interface Renderer {
  readonly view: GlView;
  dispose(): void;
}

/**
 * The one way to make a renderer: a WebGL2 canvas of width × height, and `build` run on it. No
 * WebGL2, a shader that does not compile or a lost context give `{ ok: false, error }` (the page
 * shows it), and the context is freed; `build` may throw, the caller never sees it.
 */
export function createRenderer<T extends Renderer>(width: number, height: number, label: string, build: (view: GlView) => T): GlResult<T> {
  const v = createGlView(width, height, label);
  if ('error' in v) return { ok: false, error: v.error };
  return buildRenderer(v, build);
}

/** createRenderer's second half, on a view made elsewhere (a test's fake context). */
export function buildRenderer<T extends Renderer>(view: GlView, build: (view: GlView) => T): GlResult<T> {
  try {
    return { ok: true, value: build(view) };
  } catch (e) {
    disposeGlView(view);
    return { ok: false, error: `The WebGL comparison is off: ${e instanceof Error ? e.message : String(e)}` };
  }
}
