// #/shading's page parts that page.ts wires together: the layout of the controls and views, the
// pointer and the keys on our view, and the drawing of a frame with its numbers.
import type { Body } from '../../geometry/body.ts';
import { BODY_NAMES } from '../../geometry/bodies.ts';
import type { Kit } from '../../app/page-kit.ts';
import { h } from '../../ui/dom.ts';
import { bodySource, type BodySource } from '../../ui/body-source.ts';
import { schema } from './params.ts';
import { attachInteraction } from './interaction.ts';
import type { statsPanel } from './stats.ts';
import { type ShadingPicture, sceneOptions } from './picture.ts';
import { type EyeNote, round3 } from './eye-note.ts';
import { attachKeys } from './keys.ts';
import { colourInput, modeSelects, numberFields, sizeSelect, toggles, vecFields, type ControlHooks } from './controls.ts';
import type { Changes } from './changes.ts';

type K = Kit<typeof schema>;
type Stats = ReturnType<typeof statsPanel>;

/** The body select, filled with the bundled bodies (a file's link shows the bunny there); a choice goes to `choose`. */
export function bodySelect(kit: K, choose: (name: string) => void): HTMLSelectElement {
  const select = h('select', { 'aria-label': 'body', id: 'shading-body' });
  for (const b of BODY_NAMES) select.append(h('option', { value: b, text: b }));
  select.value = kit.p.body === 'file' ? 'bunny' : kit.p.body;
  select.addEventListener('change', () => choose(select.value), { signal: kit.signal });
  return select;
}

/** A function that shows `text` as a notice in `message`, once: a second call replaces the first. */
export function noticeOnce(message: HTMLElement, text: string): () => void {
  let note: HTMLElement | null = null;
  return () => {
    note?.remove();
    note = message.appendChild(h('div', { class: 'notice info', text }));
  };
}

/** Where the page's body comes from: the select, a dropped or picked .obj (at most `maxFaces` triangles), a link. */
export function shadingSource(
  kit: K,
  o: { bodyInput: HTMLSelectElement; zone: HTMLElement; message: HTMLElement; maxFaces: number; onBody: (b: Body, name: string) => void },
): BodySource {
  return bodySource(kit, {
    key: 'body',
    saveOnly: true,
    select: o.bodyInput,
    dropTarget: o.zone,
    picker: { label: 'Open .obj…', accept: '.obj,text/plain', id: 'shading-file' },
    message: o.message,
    slot: 'shading',
    fallback: 'bunny',
    maxFaces: { count: o.maxFaces, verb: 'shades', note: ' (#/body and #/projection draw larger files as wireframes)' },
    onBody: (b, info) => b && o.onBody(b, info.name),
  });
}

/** The elements the page builds itself and the layout places. */
export interface LayoutParts {
  bodyInput: HTMLSelectElement;
  sourceEl: HTMLElement;
  hooks: ControlHooks;
  message: HTMLElement;
  eyeNote: EyeNote;
  zone: HTMLElement;
  stats: Stats;
}

/** Places the controls, the views' drop zone, the numbers and the walk into the page's root. */
export function shadingLayout(kit: K, o: LayoutParts): void {
  kit.root.append(
    h(
      'div',
      { class: 'shading-page' },
      h(
        'section',
        { class: 'panel' },
        h(
          'div',
          { class: 'row' },
          h('label', { class: 'field' }, h('span', { text: 'body' }), o.bodyInput),
          o.sourceEl,
          ...modeSelects(kit).map((w) => w.el),
          sizeSelect(kit, o.hooks.resize).el,
        ),
        h('div', { class: 'row' }, ...toggles(kit, o.hooks)),
        h('div', {}, ...vecFields(kit, 'eye'), ...vecFields(kit, 'gaze')),
        h(
          'div',
          {},
          ...vecFields(kit, 'light'),
          colourInput(kit, 'colour', 'body colour', o.hooks.rgbOn),
          colourInput(kit, 'lightColour', 'light colour', o.hooks.rgbOn),
        ),
        h('div', {}, ...numberFields(kit)),
        o.message,
        o.eyeNote.element,
      ),
      o.zone,
      o.stats.element,
      kit.slot('walk'),
    ),
  );
}

/** The pointer (drag the eye, the light, the extent) and the keys on our view; `moved` after a drag has changed p. */
export function shadingPointerAndKeys(kit: K, picture: ShadingPicture, moved: (isDrag: boolean) => void, changed: () => void): void {
  const p = kit.p;
  const interaction = attachInteraction(
    picture.ours,
    () => p,
    (what, isDrag) => {
      if (what !== 'extent') p[what] = p[what].map(round3);
      moved(isDrag);
    },
    kit.signal,
  );
  picture.addOverlay(p, () => interaction);
  attachKeys(
    picture.ours,
    picture.diffView,
    p,
    () => {
      kit.refresh();
      changed();
    },
    kit.signal,
    kit.say,
  );
}

/** What a frame reads from the page. */
export interface DrawingParts {
  picture: ShadingPicture;
  changes: Changes;
  eyeNote: EyeNote;
  stats: Stats;
  /** The body shown and how many bodies have been shown (the eye check runs again for a new one). */
  body(): { body: Body | null; gen: number };
  /** After the numbers were shown: the fields follow a drag with them. */
  afterStats(): void;
}

/** Draws each frame: our picture (and the comparison when due), the eye note and the numbers. */
export function shadingDrawing(kit: K, o: DrawingParts): void {
  const { picture, changes, eyeNote, stats } = o;
  const p = kit.p;
  let compared = 0,
    frames = 0,
    frameMs = 0,
    lastStatsAt = 0;
  kit.draw(() => {
    if (!picture.hasScene) return;
    const t0 = performance.now();
    const r = picture.render(sceneOptions(p), !changes.dragging);
    frames++;
    const { body, gen } = o.body();
    eyeNote.check(r.st.ok ? null : r.st.error, p.eye, body, gen);
    if (!r.st.ok) return stats.update(r.st, r.ms, null, null);
    if (r.compared) stats.element.dataset.compared = String(++compared); // for tests: a fresh comparison is on screen
    // the numbers follow at most 5 times a second while dragging (a relayout per frame costs frames)
    const now = performance.now();
    if (!changes.dragging || now - lastStatsAt > 200) {
      stats.update(r.st, r.ms, p.gl ? picture.lastDiff : null, r.glError);
      lastStatsAt = now;
      o.afterStats();
    }
    const whole = performance.now() - t0;
    frameMs = frameMs ? frameMs * 0.9 + whole * 0.1 : whole;
    stats.element.dataset.frames = String(frames); // for the browser benchmark
    stats.element.dataset.ms = frameMs.toFixed(2); // running mean of the whole frame (ours + comparison when due)
  });
}
