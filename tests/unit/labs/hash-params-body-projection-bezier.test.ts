// The URL-hash parameters of #/body, #/projection and #/bezier: whatever text a link puts in any
// key, reading never throws and yields values in range (no NaN, no Infinity), and what the page
// writes reads back unchanged.
import { describe, it, expect } from 'vitest';
import fc from 'fast-check';
import { readParams, type Schema } from '../../../src/formats/params.ts';
import { describeHashParams, NASTY, type PageParams } from './hash-params-shared.ts';
import * as body from '../../../src/labs/body/params.ts';
import * as projection from '../../../src/labs/projection/page.ts';
import * as bezier from '../../../src/labs/bezier/page.ts';
import { MAX_POINTS, MIN_POINTS } from '../../../src/labs/bezier/params.ts';

const nasty = fc.constantFrom(...NASTY, ';;', '1,2;3', 'centre', 'file', 'cube', 'bunny', 'true', 'false', '1,1,3', '0,0,0;1,1,1');
const nums = fc.array(fc.oneof(fc.integer({ min: -20, max: 500 }), fc.double()), { maxLength: 40 });
const text = fc.oneof(
  fc.string({ maxLength: 60 }),
  fc.double().map(String),
  fc.integer({ min: -1e6, max: 1e6 }).map(String),
  nasty,
  fc.tuple(nums, fc.constantFrom(',', ' ', ';')).map(([a, sep]) => a.join(sep)),
  // point lists "x,y,z;x,y,z" with garbage mixed in
  fc
    .array(
      fc.tuple(
        nums.map((a) => a.slice(0, 3).join(',')),
        fc.boolean(),
      ),
      { maxLength: 120 },
    )
    .map((g) => g.map(([s, bad]) => (bad ? s + 'x' : s)).join(';')),
);

const triple = (v: unknown) => {
  expect(Array.isArray(v) && v.length === 3).toBe(true);
};
const pages: PageParams[] = [
  [
    'body',
    body.schema,
    (v) => {
      const t = v.test as number[];
      expect(t.length === 0 || t.length === 3).toBe(true);
    },
  ],
  [
    'projection',
    projection.schema,
    (v) => {
      triple(v.eye);
      triple(v.gaze);
      const poly = v.poly as number[];
      expect(poly.length % 3 === 0 && poly.length >= 9 && poly.length <= 3000).toBe(true);
    },
  ],
  [
    'bezier',
    bezier.schema as Schema,
    (v) => {
      triple(v.eye);
      triple(v.gaze);
      const pts = v.pts as number[][];
      expect(pts.length).toBeGreaterThanOrEqual(MIN_POINTS);
      expect(pts.length).toBeLessThanOrEqual(MAX_POINTS);
      for (const q of pts) expect(q).toHaveLength(3);
    },
  ],
];

describeHashParams(pages, text, 300);

describe('#/bezier pts in the link', () => {
  it('keeps 4 decimals as it writes them and refuses coordinates beyond ±1e6', async () => {
    const { parsePoints, formatPoints, MAX_COORD } = await import('../../../src/labs/bezier/params.ts');
    expect(parsePoints('0.123456,0,-0.00001;1,1,1')).toEqual([
      [0.1235, 0, 0],
      [1, 1, 1],
    ]);
    expect(parsePoints(`${MAX_COORD * 10},0,0;0,0,0`)).toBeNull();
    const p = parsePoints('5e-324,0;1e6,-1e6,2')!;
    expect(parsePoints(formatPoints(p))).toEqual(p);
  });
});

describe('#/projection and #/bezier: coordinates beyond ±1e6 in the link', () => {
  it('fall back to the default and name the range; ±1e6 itself is kept', () => {
    const cases: [Schema, string, string][] = [
      [projection.schema, 'eye', '1e308,0,0'],
      [projection.schema, 'gaze', '0,-1000001,0'],
      [projection.schema, 'poly', '1e308,0,0,0,1,0,0,0,1'],
      [bezier.schema as Schema, 'gaze', '1e308,1e308,1e308'],
      [bezier.schema as Schema, 'eye', '0,0,-2e6'],
    ];
    for (const [s, k, raw] of cases) {
      const { values, problems } = readParams(s, new URLSearchParams({ [k]: raw }));
      expect(values[k], `${k}=${raw}`).toEqual(s[k].default);
      expect(problems, `${k}=${raw}`).toEqual([expect.stringMatching(new RegExp(`^${k}: .* beyond ±1e6; using the default$`))]);
    }
    expect(readParams(projection.schema, new URLSearchParams({ eye: '1e6,-1e6,1e6' })).values.eye).toEqual([1e6, -1e6, 1e6]);
    expect(readParams(bezier.schema as Schema, new URLSearchParams({ gaze: '-1e6,0,1e6' })).values.gaze).toEqual([-1e6, 0, 1e6]);
  });
});
