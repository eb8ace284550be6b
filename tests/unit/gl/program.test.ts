// The WebGL helper on a recording stand-in for a WebGL2 context (Vitest runs in node, without
// WebGL): locations are looked up once at link time, every buffer and vertex array made is freed
// by dispose, and a shader that does not compile becomes an error value, never a throw.
import { describe, it, expect } from 'vitest';
import { linkProgram, buildRenderer } from '../../../src/gl/program.ts';
import type { GlView } from '../../../src/gl/glview.ts';

/** A stand-in context: counts calls, tracks live objects, fails compilation of sources containing `BROKEN`. */
function fakeGl() {
  const calls = new Map<string, number>();
  const live = new Set<object>();
  let lost = false;
  const count = (name: string) => calls.set(name, (calls.get(name) ?? 0) + 1);
  const make = (kind: string) => {
    count(`create${kind}`);
    const o = { kind, source: '' };
    live.add(o);
    return o;
  };
  const free = (kind: string) => (o: object) => {
    count(`delete${kind}`);
    live.delete(o);
  };
  const gl = {
    VERTEX_SHADER: 1,
    FRAGMENT_SHADER: 2,
    COMPILE_STATUS: 3,
    LINK_STATUS: 4,
    ARRAY_BUFFER: 5,
    ELEMENT_ARRAY_BUFFER: 6,
    STATIC_DRAW: 7,
    DYNAMIC_DRAW: 8,
    FLOAT: 9,
    createShader: () => make('Shader'),
    shaderSource: (s: { source: string }, src: string) => (s.source = src),
    compileShader: () => count('compileShader'),
    getShaderParameter: (s: { source: string }) => !s.source.includes('BROKEN'),
    getShaderInfoLog: () => "ERROR: 0:1: 'BROKEN' : syntax error",
    deleteShader: free('Shader'),
    createProgram: () => make('Program'),
    attachShader: () => {},
    linkProgram: () => {},
    getProgramParameter: () => true,
    deleteProgram: free('Program'),
    getAttribLocation: (_p: object, name: string) => (count('getAttribLocation'), name === 'a_unused' ? -1 : 0),
    getUniformLocation: (_p: object, name: string) => (count('getUniformLocation'), { name }),
    useProgram: () => count('useProgram'),
    createVertexArray: () => make('VertexArray'),
    bindVertexArray: () => {},
    deleteVertexArray: free('VertexArray'),
    createBuffer: () => make('Buffer'),
    bindBuffer: () => {},
    bufferData: () => count('bufferData'),
    deleteBuffer: free('Buffer'),
    enableVertexAttribArray: () => count('enableVertexAttribArray'),
    vertexAttribPointer: () => {},
    getExtension: () => ({ loseContext: () => (lost = true) }),
  };
  return { gl: gl as unknown as WebGL2RenderingContext, calls, live, isLost: () => lost };
}

const VS = 'void main() {}';
const FS = 'void main() {}';

describe('gl/program: one program, its locations found once', () => {
  it('looks each attribute and uniform up at link time only, however often it is used', () => {
    const f = fakeGl();
    const p = linkProgram(f.gl, { vertex: VS, fragment: FS, attributes: ['a_pos', 'a_unused'], uniforms: ['u_size', 'u_color'] });
    for (let i = 0; i < 5; i++) p.use();
    expect(f.calls.get('getAttribLocation')).toBe(2);
    expect(f.calls.get('getUniformLocation')).toBe(2);
    expect(f.calls.get('useProgram')).toBe(5);
    expect(p.a).toEqual({ a_pos: 0, a_unused: -1 });
    expect(p.u.u_color).toEqual({ name: 'u_color' });
  });

  it('makes one buffer per attribute of a vertex array, re-uploads into it, and skips attributes the compiler removed', () => {
    const f = fakeGl();
    const p = linkProgram(f.gl, { vertex: VS, fragment: FS, attributes: ['a_pos', 'a_unused'], uniforms: [] });
    const va = p.vertexArray();
    va.attribute('a_pos', 2, new Float32Array(4));
    va.attribute('a_pos', 2, new Float32Array(6));
    va.attribute('a_unused', 3, new Float32Array(3));
    va.indices(new Uint32Array(2));
    va.indices(new Uint32Array(4));
    expect(f.calls.get('createBuffer')).toBe(3);
    expect(f.calls.get('bufferData')).toBe(5);
    expect(f.calls.get('enableVertexAttribArray')).toBe(1);
  });

  it('dispose frees the program and every vertex array and buffer made from it', () => {
    const f = fakeGl();
    const p = linkProgram(f.gl, { vertex: VS, fragment: FS, attributes: ['a_pos'], uniforms: ['u_size'] });
    for (let i = 0; i < 2; i++) {
      const va = p.vertexArray();
      va.attribute('a_pos', 2, new Float32Array(2));
      va.indices(new Uint32Array(2));
    }
    expect(f.live.size).toBe(7); // the program, 2 vertex arrays, 2 + 2 buffers
    p.dispose();
    expect(f.live.size).toBe(0);
  });
});

describe('gl/program: a renderer is a value or an error', () => {
  const view = (gl: WebGL2RenderingContext) => ({ gl, width: 4, height: 3 }) as unknown as GlView;

  it('a shader that does not compile gives { ok: false, error } with the compiler log, and frees the context', () => {
    const f = fakeGl();
    const r = buildRenderer(view(f.gl), (v) => {
      linkProgram(v.gl, { vertex: VS, fragment: 'BROKEN', attributes: [], uniforms: [] });
      return { view: v, dispose: () => {} };
    });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error).toBe("The WebGL comparison is off: shader does not compile: ERROR: 0:1: 'BROKEN' : syntax error");
    expect(f.isLost()).toBe(true);
    expect(f.live.size).toBe(0); // the vertex shader that did compile is deleted too
  });

  it('a working build gives { ok: true, value } and keeps the context', () => {
    const f = fakeGl();
    const r = buildRenderer(view(f.gl), (v) => ({
      view: v,
      dispose: () => {},
      p: linkProgram(v.gl, { vertex: VS, fragment: FS, attributes: [], uniforms: [] }),
    }));
    expect(r.ok).toBe(true);
    if (r.ok) expect(r.value.view.width).toBe(4);
    expect(f.isLost()).toBe(false);
  });
});
