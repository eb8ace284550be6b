// The URL-hash parameters of #/vectors, #/line and #/polygon: whatever text a link puts in any key,
// reading never throws and yields values in range (no NaN, no Infinity, points on the canvas).
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { readParams } from '../../../src/formats/params.ts';
import { describeHashParams, NASTY, type PageParams } from './hash-params-shared.ts';
import * as line from '../../../src/labs/line/params.ts';
import * as polygon from '../../../src/labs/polygon/params.ts';
import * as vectors from '../../../src/labs/vectors/params.ts';

/** Text a link may hold: anything, number-like text, lists, and the values that break naive parsers. */
const nasty = fc.constantFrom(...NASTY, '10,10 20,20 30,10');
const text = fc.oneof(
  fc.string({ maxLength: 60 }),
  fc.double().map(String),
  fc.integer({ min: -1e6, max: 1e6 }).map(String),
  nasty,
  fc
    .tuple(fc.array(fc.oneof(fc.integer({ min: -20, max: 500 }), fc.double()), { maxLength: 140 }), fc.constantFrom(',', ' ', ';'))
    .map(([a, sep]) => a.join(sep)),
);

/** #/vectors' number-list keys (all but the step-throughs' `bstep` and `estep`, whole numbers). */
const vectorLists = (Object.keys(vectors.schema) as (keyof typeof vectors.schema)[]).filter(
  (k) => k !== 'bstep' && k !== 'estep',
) as Exclude<keyof typeof vectors.schema, 'bstep' | 'estep'>[];

const pages: PageParams[] = [
  [
    'vectors',
    vectors.schema,
    (v) => {
      for (const k of vectorLists) expect((v[k] as number[]).length).toBe(vectors.schema[k].default.length);
    },
  ],
  ['line', line.schema],
  [
    'polygon',
    polygon.schema,
    (v) => {
      const pts = v.pts as [number, number][];
      expect(pts.length).toBeLessThanOrEqual(polygon.MAX_VERTICES);
      for (const [x, y] of pts)
        expect(Number.isInteger(x) && Number.isInteger(y) && x >= 0 && y >= 0 && x < polygon.WIDTH && y < polygon.HEIGHT).toBe(true);
    },
  ],
];

describeHashParams(pages, text, 600);

describe('polygon vertex list (the field and the pts key)', () => {
  it('property: a valid list round-trips; more than MAX_VERTICES or a point off the canvas is refused', () => {
    const pt = fc.tuple(fc.integer({ min: -5, max: polygon.WIDTH + 5 }), fc.integer({ min: -5, max: polygon.HEIGHT + 5 }));
    fc.assert(
      fc.property(fc.array(pt, { maxLength: polygon.MAX_VERTICES + 3 }), fc.constantFrom(' ', ',', ', ', ';'), (pts, sep) => {
        const r = polygon.parseVertexList(pts.map(([x, y]) => `${x},${y}`).join(sep));
        const fits =
          pts.length <= polygon.MAX_VERTICES && pts.every(([x, y]) => x >= 0 && y >= 0 && x < polygon.WIDTH && y < polygon.HEIGHT);
        if (pts.length === 0) expect(r).toEqual(fits ? r : null);
        else expect(r).toEqual(fits ? pts : null);
      }),
    );
  });
});

describe('#/vectors entries stay within ±1e6', () => {
  it('property: a link with an entry beyond ±MAX_ENTRY in any key falls back to the default and names the range', () => {
    const keys = vectorLists;
    fc.assert(
      fc.property(
        fc.constantFrom(...keys),
        fc.double({ min: 1e6, max: 1e308, noNaN: true, noDefaultInfinity: true }).filter((x) => x > vectors.MAX_ENTRY),
        fc.boolean(),
        (k, big, neg) => {
          const def = vectors.schema[k].default;
          const text = def.map((x, i) => (i === 0 ? String(neg ? -big : big) : String(x))).join(',');
          const { values, problems } = readParams(vectors.schema, new URLSearchParams({ [k]: text }));
          expect(values[k]).toEqual(def);
          expect(problems).toHaveLength(1);
          expect(problems[0]).toMatch(new RegExp(`^${k}: .* has a number beyond ±1e6; using the default$`));
        },
      ),
    );
  });
});
