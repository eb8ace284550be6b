// The triangle fill rule, settled against WebGL itself: small triangles whose edges pass exactly
// through pixel centres, drawn by WebGL2 into a bare canvas (window coordinates y up, GL row r is
// window row r, as src/gl/glview.ts reads them back) and by our src/raster/triangle.ts; the painted
// pixel sets must be the same. Which edges own the centres on them is what is compared.
import { test, expect } from './fixtures.ts';
import { Framebuffer } from '../../src/raster/framebuffer.ts';
import { rasterizeTriangle, fullState, type FragmentProgram } from '../../src/raster/triangle.ts';

const SIZE = 32;
type Tri = [number, number, number, number, number, number]; // x0 y0 x1 y1 x2 y2, window coordinates

/** Pixel centre (i, j) in window coordinates. */
const c = (i: number, j: number): [number, number] => [i + 0.5, j + 0.5];

function triangles(): { name: string; t: Tri }[] {
  const out: { name: string; t: Tri }[] = [];
  const add = (name: string, a: [number, number], b: [number, number], d: [number, number]) => {
    out.push({ name, t: [...a, ...b, ...d] });
    out.push({ name: name + ' (other winding)', t: [...a, ...d, ...b] });
  };
  // the square with corners at the centres of (4,4) and (12,12), as two triangles each way
  add('lower right half of a square', c(4, 4), c(12, 4), c(12, 12));
  add('upper left half of a square', c(4, 4), c(12, 12), c(4, 12));
  add('lower left half of a square', c(4, 4), c(12, 4), c(4, 12));
  add('upper right half of a square', c(12, 4), c(12, 12), c(4, 12));
  // a horizontal edge at the bottom, then at the top; slopes 1/2, 2 and 1 through centres
  add('flat bottom', c(3, 5), c(19, 5), c(9, 15));
  add('flat top', c(3, 15), c(19, 15), c(9, 5));
  add('slope 1/2 and 2', c(2, 2), c(22, 12), c(7, 12));
  add('thin sliver', c(1, 1), c(29, 15), c(27, 14));
  // random triangles with vertices on pixel centres: many edges run through further centres
  let s = 7;
  const rnd = (n: number) => (s = (s * 1103515245 + 12345) & 0x7fffffff) % n;
  for (let k = 0; k < 60; k++) {
    const g = k % 2 ? 1 : 4; // a coarse lattice gives many horizontal and vertical edges
    const p = () => c(1 + rnd(Math.floor(29 / g)) * g, 1 + rnd(Math.floor(29 / g)) * g);
    const [a, b, d] = [p(), p(), p()];
    if ((b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]) === 0) continue;
    out.push({ name: `random ${k}`, t: [...a, ...b, ...d] });
  }
  return out;
}

/** Our rasterizer's pixels for one triangle, as "x,y" in window coordinates (y up). */
function ours(t: Tri): string[] {
  const fb = new Framebuffer(SIZE, SIZE);
  const hit: string[] = [];
  const program: FragmentProgram = {
    varyings: 0,
    fragment(_v, _f, x, y) {
      hit.push(`${x},${y}`);
      return 1;
    },
  };
  rasterizeTriangle(fb, Float64Array.of(t[0], t[1], 1, t[2], t[3], 1, t[4], t[5], 1), program, 0, fullState(fb, true, false));
  return hit.sort();
}

test('triangles with edges through pixel centres: WebGL and our rasterizer paint the same pixels', async ({ page }) => {
  await page.goto('#/');
  const tris = triangles();
  const gl = await page.evaluate(
    ({ tris, size }) => {
      const canvas = document.createElement('canvas');
      canvas.width = canvas.height = size;
      const g = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true })!;
      const sh = (type: number, src: string) => {
        const s = g.createShader(type)!;
        g.shaderSource(s, src);
        g.compileShader(s);
        return s;
      };
      const prog = g.createProgram()!;
      // window coordinates to clip space: p / size · 2 − 1 is exact in float32 for size a power of two
      g.attachShader(
        prog,
        sh(
          g.VERTEX_SHADER,
          '#version 300 es\nin vec2 p; uniform float n; void main() { gl_Position = vec4(p / n * 2.0 - 1.0, 0.0, 1.0); }',
        ),
      );
      g.attachShader(prog, sh(g.FRAGMENT_SHADER, '#version 300 es\nprecision highp float; out vec4 o; void main() { o = vec4(1.0); }'));
      g.linkProgram(prog);
      g.useProgram(prog);
      g.uniform1f(g.getUniformLocation(prog, 'n'), size);
      g.bindBuffer(g.ARRAY_BUFFER, g.createBuffer());
      const loc = g.getAttribLocation(prog, 'p');
      g.enableVertexAttribArray(loc);
      g.vertexAttribPointer(loc, 2, g.FLOAT, false, 0, 0);
      g.viewport(0, 0, size, size);
      const px = new Uint8Array(size * size * 4);
      return tris.map((t) => {
        g.clearColor(0, 0, 0, 1);
        g.clear(g.COLOR_BUFFER_BIT);
        g.bufferData(g.ARRAY_BUFFER, new Float32Array(t), g.STREAM_DRAW);
        g.drawArrays(g.TRIANGLES, 0, 3);
        g.readPixels(0, 0, size, size, g.RGBA, g.UNSIGNED_BYTE, px); // row r is window row y = r
        const hit: string[] = [];
        for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) if (px[(y * size + x) * 4] > 127) hit.push(`${x},${y}`);
        return hit.sort();
      });
    },
    { tris: tris.map((t) => t.t), size: SIZE },
  );
  let onEdges = 0;
  tris.forEach(({ name, t }, i) => {
    const mine = ours(t);
    expect(mine, `${name}: [${t.join(', ')}]`).toEqual(gl[i]);
    // how many centres lie exactly on an edge (the pixels the rule decides)
    for (let y = 0; y < SIZE; y++)
      for (let x = 0; x < SIZE; x++)
        for (let e = 0; e < 3; e++) {
          const [ax, ay, bx, by] = [t[e * 2], t[e * 2 + 1], t[((e + 1) % 3) * 2], t[((e + 1) % 3) * 2 + 1]];
          const cross = (bx - ax) * (y + 0.5 - ay) - (by - ay) * (x + 0.5 - ax);
          const within = (x + 0.5 - ax) * (x + 0.5 - bx) <= 0 && (y + 0.5 - ay) * (y + 0.5 - by) <= 0;
          if (cross === 0 && within) onEdges++;
        }
  });
  expect(onEdges, 'pixel centres exactly on an edge').toBeGreaterThan(1000);
});

test('the square from the centre of (4,4) to (12,12): WebGL fills x, y = 4 … 11 (the left and bottom edges)', async () => {
  // what the first test shows WebGL doing, spelled out for our rasterizer alone
  const square = [...ours([...c(4, 4), ...c(12, 4), ...c(12, 12)]), ...ours([...c(4, 4), ...c(12, 12), ...c(4, 12)])];
  const want: string[] = [];
  for (let y = 4; y < 12; y++) for (let x = 4; x < 12; x++) want.push(`${x},${y}`);
  expect(square.sort()).toEqual(want.sort());
});
