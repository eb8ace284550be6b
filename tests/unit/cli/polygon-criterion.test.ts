// In the CLI, a concave polygon is not reported as passing criterion 3.2.
import { describe, it, expect } from 'vitest';
import { runCli } from '../../test-utils.ts';

describe('icg polygon and criterion 3.2', () => {
  it('a concave clockwise polygon: names the edge that breaks 3.2 instead of saying it holds', async () => {
    const r = await runCli(['polygon', '--points', '50,50 150,250 250,50 150,120']);
    expect(r.code).toBe(0);
    expect(r.out).toMatch(/criterion 3\.2 fails at edge b2 \(V_i\+2 · b_i > 0\)/);
    expect(r.out).not.toMatch(/clockwise order \(criterion 3\.2\)/);
    expect(r.out).toMatch(/not convex: V0 lies outside the line of edge V2→V3/);
  });
  it('the assignment example still passes 3.2', async () => {
    const r = await runCli(['polygon', '--points', '50,200 150,350 300,150 100,50']);
    expect(r.out).toMatch(/clockwise order: criterion 3\.2 holds/);
  });
});
