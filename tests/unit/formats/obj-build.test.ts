// The limits of a user's OBJ file on the 3D pages, and the line-numbered message.
import { describe, it, expect } from 'vitest';
import { buildObjBody, objErrorText, MAX_PAGE_OBJ_BYTES } from '../../../src/formats/obj-build.ts';
import { CUBE_OBJ } from '../../../src/geometry/bodies.ts';

describe('buildObjBody', () => {
  it('a valid file gives its body', () => {
    const r = buildObjBody('cube.obj', CUBE_OBJ);
    expect(r.ok && r.body.faceCount).toBe(12);
    expect(r.ok && r.body.name).toBe('cube.obj');
  });
  it('a malformed line is named', () => {
    const r = buildObjBody('bad.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n');
    expect(r.ok).toBe(false);
    if (!r.ok) expect(objErrorText('bad.obj', r)).toMatch(/^bad\.obj: line 4: /);
  });
  it('too many triangles or too long a text is refused with the limit in the message', () => {
    const many = buildObjBody('m.obj', CUBE_OBJ, { maxChars: MAX_PAGE_OBJ_BYTES, maxFaces: 11 });
    expect(many.ok).toBe(false);
    if (!many.ok) {
      expect(many.line).toBe(0);
      expect(objErrorText('m.obj', many)).toBe('m.obj: it has 12 triangles; this page accepts at most 11 so that it stays responsive');
    }
    const long = buildObjBody('l.obj', CUBE_OBJ, { maxChars: 100, maxFaces: 1e6 });
    expect(!long.ok && long.error).toMatch(/larger than/);
    expect(buildObjBody('ok.obj', CUBE_OBJ, { maxChars: CUBE_OBJ.length, maxFaces: 12 }).ok).toBe(true);
  });
});
