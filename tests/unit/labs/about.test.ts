// The words of each lab live as data in src/labs/<id>/about.json; lab.ts casts them to LabAbout,
// so this test is where their shape is checked.
import { describe, expect, it } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { labs as LABS } from '../../../src/labs/index.ts';

const text = (v: unknown) => typeof v === 'string' && v.trim().length > 0;

describe('about.json of every lab', () => {
  it.each(LABS.map((l) => [l.id, l] as const))('%s: title, summary, help and keys have their shape', (_, lab) => {
    expect(text(lab.title) && text(lab.summary) && text(lab.help.asks)).toBe(true);
    expect(lab.help.formulas.length).toBeGreaterThan(0);
    for (const f of lab.help.formulas) expect(text(f.tex) && text(f.note)).toBe(true);
    for (const list of [lab.help.tryThis, lab.help.controls]) expect(list.length > 0 && list.every(text)).toBe(true);
    expect(text(lab.keys.focus)).toBe(true);
    for (const k of lab.keys.keys) expect(k.length === 2 && k.every(text)).toBe(true);
  });

  it.each(LABS.map((l) => [l.id, l] as const))('%s: the page’s heading (Lab N: …) and lead paragraph', (_, lab) => {
    expect(lab.heading.startsWith(`Lab ${lab.lab}: `)).toBe(true);
    expect(text(lab.lead)).toBe(true);
  });

  it('no lab writes its heading or lead by hand: the page kit makes them from about.json', () => {
    const dir = join(__dirname, '../../../src/labs');
    const byHand: string[] = [];
    for (const id of readdirSync(dir, { withFileTypes: true }).filter((d) => d.isDirectory()))
      for (const f of readdirSync(join(dir, id.name)).filter((n) => n.endsWith('.ts'))) {
        const src = readFileSync(join(dir, id.name, f), 'utf8');
        if (/h\(\s*'h1'|class: 'lead'/.test(src)) byHand.push(`${id.name}/${f}`);
      }
    expect(byHand).toEqual([]);
  });
});
