// OBJ parsing throughput (MB/s) on a generated ~50 MB file, ours against webgl-obj-loader in the
// same run; also the bunny's wireframe per frame and the point-in-body tests.
import * as OBJLoader from 'webgl-obj-loader';
import { bench } from './harness.ts';
import { parseObj } from '../src/formats/obj.ts';
import { pointInBody } from '../src/geometry/inside.ts';
import { loadBundledBody } from '../src/formats/obj-build.ts';
import { Framebuffer } from '../src/raster/framebuffer.ts';
import { viewTransform } from '../src/view/transform.ts';
import { makeViewport } from '../src/view/viewport.ts';
import { drawWireframe } from '../src/view/wireframe.ts';

/** A wavy N×N grid: `v` lines with 6 decimals, quads written as two triangles, some with v/vt/vn. */
function generateObj(n: number): string {
  const parts: string[] = ['# generated grid for the OBJ benchmark'];
  for (let i = 0; i < n; i++)
    for (let j = 0; j < n; j++)
      parts.push(`v ${(i / n).toFixed(6)} ${(j / n).toFixed(6)} ${(0.1 * Math.sin(i * 0.1) * Math.cos(j * 0.1)).toFixed(6)}`);
  parts.push('vt 0 0', 'vn 0 0 1');
  for (let i = 0; i < n - 1; i++)
    for (let j = 0; j < n - 1; j++) {
      const a = i * n + j + 1,
        b = a + 1,
        c = a + n,
        d = c + 1;
      if ((i + j) % 4 === 0) parts.push(`f ${a}/1/1 ${b}/1/1 ${d}/1/1`, `f ${a}/1/1 ${d}/1/1 ${c}/1/1`);
      else parts.push(`f ${a} ${b} ${d}`, `f ${a} ${d} ${c}`);
    }
  return parts.join('\n') + '\n';
}

const N = 810; // about 50 MB
const text = generateObj(N);
const mb = Buffer.byteLength(text) / 1048576;
console.log(`generated OBJ: ${mb.toFixed(1)} MB, ${N * N} vertices, ${2 * (N - 1) * (N - 1)} triangles`);
const r = parseObj(text);
if (!r.ok) throw new Error(`the generated file does not parse: line ${r.line}: ${r.error}`);

const Mesh =
  (OBJLoader as unknown as { Mesh?: new (t: string) => unknown; default?: { Mesh: new (t: string) => unknown } }).Mesh ??
  (OBJLoader as unknown as { default: { Mesh: new (t: string) => unknown } }).default.Mesh;
bench(`parseObj (ours), ${mb.toFixed(0)} MB`, () => parseObj(text), { units: mb, unitName: 'MB', minRuns: 5, minMs: 3000 });
bench(`webgl-obj-loader Mesh, ${mb.toFixed(0)} MB`, () => new Mesh(text), { units: mb, unitName: 'MB', minRuns: 3, minMs: 3000 });

const bunny = await loadBundledBody('bunny');
const fb = new Framebuffer(640, 480);
const v = viewTransform([1.5, -12, 8], bunny.centre);
if (!v.ok) throw new Error(v.error);
const vp = makeViewport(640, 480, (1.2 * Math.max(...bunny.size)) / 2);
bench(
  `bunny wireframe 640x480 (${bunny.edges.length / 2} edges)`,
  () => {
    fb.clear(0);
    drawWireframe(fb, bunny, v.T, v.H, vp, 0xffffffff);
  },
  { units: 1, unitName: 'frames' },
);
const torus = await loadBundledBody('torus');
bench(`pointInBody torus, ray casting (${torus.faceCount} faces)`, () => pointInBody(torus, [1, 0.05, 0.02]), {
  units: 1,
  unitName: 'tests',
});
bench(`pointInBody bunny, ray casting (${bunny.faceCount} faces)`, () => pointInBody(bunny, bunny.centre), { units: 1, unitName: 'tests' });
const ico = await loadBundledBody('icosphere');
bench(`pointInBody icosphere, convex 4.12 (${ico.faceCount} faces)`, () => pointInBody(ico, [0.1, 0.2, 0.3]), {
  units: 1,
  unitName: 'tests',
});
