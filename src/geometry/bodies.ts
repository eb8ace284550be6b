// The bundled bodies, by name, as OBJ texts: all of them go through the OBJ reader, as a user's file
// does (loadBundledBody in formats/obj-build.ts); the cube is exactly the file of assignment 4.6.
// The bunny comes from the npm package `bunny`, loaded with a dynamic import so Vite puts it in its
// own chunk at build time (and Node reads it as is).
export const BODY_NAMES = ['cube', 'tetrahedron', 'icosphere', 'torus', 'bunny'] as const;
export type BodyName = (typeof BODY_NAMES)[number];

export const isBodyName = (s: string): s is BodyName => (BODY_NAMES as readonly string[]).includes(s);

/** Assignment 4.6, figure 4.1: the unit cube, triangles counter-clockwise seen from outside. */
export const CUBE_OBJ = `v 0.0 0.0 0.0
v 0.0 0.0 1.0
v 1.0 0.0 0.0
v 1.0 0.0 1.0
v 1.0 1.0 0.0
v 1.0 1.0 1.0
v 0.0 1.0 0.0
v 0.0 1.0 1.0
# comment
f 1 3 2
f 3 4 2
f 3 5 4
f 5 6 4
f 5 7 6
f 7 8 6
f 7 1 8
f 1 2 8
f 1 5 3
f 1 7 5
f 2 4 6
f 2 6 8
`;

const fmt = (x: number) => String(Number(x.toFixed(9)) + 0);

function toObj(title: string, verts: number[][], faces: number[][]): string {
  const lines = [
    `# ${title}`,
    ...verts.map((p) => `v ${fmt(p[0])} ${fmt(p[1])} ${fmt(p[2])}`),
    ...faces.map((f) => `f ${f.map((i) => i + 1).join(' ')}`),
  ];
  return lines.join('\n') + '\n';
}

/** Reorders a triangle so its normal points along `out` (counter-clockwise seen from outside, as 4.6 asks). */
function orient(verts: number[][], f: number[], out: number[]): number[] {
  const [a, b, c] = f.map((i) => verts[i]);
  const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
    w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
  const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
  return n[0] * out[0] + n[1] * out[1] + n[2] * out[2] >= 0 ? f : [f[0], f[2], f[1]];
}
const centroid = (verts: number[][], f: number[]) => [0, 1, 2].map((k) => (verts[f[0]][k] + verts[f[1]][k] + verts[f[2]][k]) / 3);

function tetrahedronObj(): string {
  const v = [
    [1, 1, 1],
    [1, -1, -1],
    [-1, 1, -1],
    [-1, -1, 1],
  ];
  const f = [
    [0, 1, 2],
    [0, 3, 1],
    [0, 2, 3],
    [1, 3, 2],
  ].map((t) => orient(v, t, centroid(v, t)));
  return toObj('regular tetrahedron', v, f);
}

/** An icosahedron subdivided `levels` times, every new vertex pushed out to the unit sphere. */
function icosphereObj(levels = 2): string {
  const t = (1 + Math.sqrt(5)) / 2;
  let v = [
    [-1, t, 0],
    [1, t, 0],
    [-1, -t, 0],
    [1, -t, 0],
    [0, -1, t],
    [0, 1, t],
    [0, -1, -t],
    [0, 1, -t],
    [t, 0, -1],
    [t, 0, 1],
    [-t, 0, -1],
    [-t, 0, 1],
  ];
  const unit = (p: number[]) => {
    const l = Math.hypot(p[0], p[1], p[2]);
    return [p[0] / l, p[1] / l, p[2] / l];
  };
  v = v.map(unit);
  let f = [
    [0, 11, 5],
    [0, 5, 1],
    [0, 1, 7],
    [0, 7, 10],
    [0, 10, 11],
    [1, 5, 9],
    [5, 11, 4],
    [11, 10, 2],
    [10, 7, 6],
    [7, 1, 8],
    [3, 9, 4],
    [3, 4, 2],
    [3, 2, 6],
    [3, 6, 8],
    [3, 8, 9],
    [4, 9, 5],
    [2, 4, 11],
    [6, 2, 10],
    [8, 6, 7],
    [9, 8, 1],
  ];
  for (let l = 0; l < levels; l++) {
    const mid = new Map<string, number>();
    const m = (a: number, b: number) => {
      const key = a < b ? `${a},${b}` : `${b},${a}`;
      let i = mid.get(key);
      if (i === undefined) {
        i = v.length;
        v.push(unit([(v[a][0] + v[b][0]) / 2, (v[a][1] + v[b][1]) / 2, (v[a][2] + v[b][2]) / 2]));
        mid.set(key, i);
      }
      return i;
    };
    f = f.flatMap(([a, b, c]) => {
      const ab = m(a, b),
        bc = m(b, c),
        ca = m(c, a);
      return [
        [a, ab, ca],
        [b, bc, ab],
        [c, ca, bc],
        [ab, bc, ca],
      ];
    });
  }
  f = f.map((tri) => orient(v, tri, centroid(v, tri)));
  return toObj(`icosphere: icosahedron subdivided ${levels} times`, v, f);
}

/** A torus around the z axis (major radius R, tube radius r): concave, with a hole that is outside. */
function torusObj(R = 1, r = 0.4, nu = 32, nv = 16): string {
  const v: number[][] = [];
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const u = (2 * Math.PI * i) / nu,
        w = (2 * Math.PI * j) / nv;
      v.push([(R + r * Math.cos(w)) * Math.cos(u), (R + r * Math.cos(w)) * Math.sin(u), r * Math.sin(w)]);
    }
  const id = (i: number, j: number) => ((i + nu) % nu) * nv + ((j + nv) % nv);
  const f: number[][] = [];
  for (let i = 0; i < nu; i++)
    for (let j = 0; j < nv; j++) {
      const quad = [id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)];
      for (const tri of [
        [quad[0], quad[1], quad[2]],
        [quad[0], quad[2], quad[3]],
      ]) {
        const c = centroid(v, tri),
          a = Math.atan2(c[1], c[0]);
        f.push(orient(v, tri, [c[0] - R * Math.cos(a), c[1] - R * Math.sin(a), c[2]])); // away from the tube's axis
      }
    }
  return toObj(`torus R=${R} r=${r}, ${nu}x${nv} quads split into triangles`, v, f);
}

interface BunnyModule {
  positions: number[][];
  cells: number[][];
}
async function bunnyMesh(): Promise<BunnyModule> {
  const mod = (await import('bunny')) as unknown as Partial<BunnyModule> & { default?: BunnyModule };
  const b = mod.positions && mod.cells ? (mod as BunnyModule) : mod.default;
  if (!b || !b.positions || !b.cells) throw new Error('the bunny package has no positions/cells');
  return b;
}

const texts = new Map<BodyName, Promise<string>>();

/** The OBJ text of a bundled body. */
export function bundledObjText(name: BodyName): Promise<string> {
  let t = texts.get(name);
  if (!t) {
    t =
      name === 'cube'
        ? Promise.resolve(CUBE_OBJ)
        : name === 'tetrahedron'
          ? Promise.resolve(tetrahedronObj())
          : name === 'icosphere'
            ? Promise.resolve(icosphereObj())
            : name === 'torus'
              ? Promise.resolve(torusObj())
              : // the package's bunny is y-up; turned 90° about x (y → z, z → −y) to stand up in our z-up scenes
                bunnyMesh().then((b) =>
                  toObj(
                    'Stanford bunny (npm package "bunny"), turned z-up',
                    b.positions.map(([x, y, z]) => [x, -z, y]),
                    b.cells,
                  ),
                );
    texts.set(name, t);
  }
  return t;
}
