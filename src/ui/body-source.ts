// The body of labs 4–7, from one place: a bundled body chosen in the page's select, or the user's
// OBJ file (opened with the picker or dropped on the page), read in the background above 1 MB
// (obj-load.ts, with Cancel), kept in IndexedDB so that a link saying `<key>=file` brings it back
// after a reload (obj-store.ts), shown in the select as "your file: NAME", and turned to the eye
// system's z-up by the up-axis choice (src/geometry/up-axis.ts). The source writes the page's
// parameters (p[key] and p.up) and calls save(); it says what happened in its own notices inside
// `message` and replaces or removes them when the next load settles.
import type { Body } from '../geometry/body.ts';
import { isBodyName, type BodyName } from '../geometry/bodies.ts';
import { withUpAxis, type UpAxis } from '../geometry/up-axis.ts';
import { MAX_PAGE_OBJ_BYTES, loadBundledBody, objErrorText } from '../formats/obj-build.ts';
import { h } from './dom.ts';
import { attachFileDrop } from './file-drop.ts';
import { loadObjBody } from './obj-load.ts';
import { saveLastObj, loadLastObj, storeMessage } from './obj-store.ts';

/** What the page is given with a body (or with null, for a value of its select that is no body). */
export interface BodyInfo {
  /** The bundled body's name, the file's name, or the select's value when there is no body. */
  name: string;
  /** The user's file (value "file"). */
  file: boolean;
  /** The file came back from IndexedDB (a reload or a link with `<key>=file`). */
  restored: boolean;
  /** The user just chose it (opened a file, picked a body or an up axis), not a link or a reload. */
  fresh: boolean;
}

/** What the source needs of the page (the page kit is one): its parameters, how to save them, when it is left. */
export interface BodyPage {
  /** p[key] is a bundled body's name, "file", or a value the page handles (then onBody gets null); p.up the up axis. */
  readonly p: object;
  /** Writes the parameters to the link (and storage); `redraw: false` when the page draws from onBody only. */
  changed(options?: { redraw?: boolean }): void;
  readonly signal: AbortSignal;
}

export interface BodySourceOptions {
  key: string;
  /** The page draws from onBody only: saving the parameters does not redraw (default: it does). */
  saveOnly?: boolean;
  /** The page's select of bodies; "your file: NAME" is added to it (value "file") while a file is shown. */
  select: HTMLSelectElement;
  /** Where a file may be dropped. */
  dropTarget: HTMLElement;
  picker: { label: string; accept: string; id?: string };
  /** Where the source's notices (and the reading progress with Cancel) go. */
  message: HTMLElement;
  /** IndexedDB slot of the kept file (the page's route). */
  slot: string;
  /** Shown when a kept file is missing or cannot be read again (default: the cube). */
  fallback?: BodyName;
  /** Most triangles this page takes, and what it does with them ("shades"), with a note for larger files. */
  maxFaces?: { count: number; verb: string; note?: string };
  /** A dropped or opened text that need not be OBJ (a scene file); default: source.open. */
  onText?(name: string, text: string): void;
  /** A body to show (already turned by the up axis), or null for a value that is no body. */
  onBody(body: Body | null, info: BodyInfo): void;
}

export interface BodySource {
  /** The file picker and the up-axis choice, to place in the page's row of controls. */
  el: HTMLElement;
  input: HTMLInputElement;
  upSelect: HTMLSelectElement;
  /** The user's OBJ text (opened, dropped, or handed over by onText). */
  open(name: string, text: string): void;
  /** The user chose `value` in the select: bundled bodies come with up = z. */
  choose(value: string): void;
  /** Shows what the parameters say (call once the page is built, and after a link, back/forward or Reset changed them). */
  sync(): Promise<void>;
  /** The name of the user's file while it is shown, else ''. */
  readonly fileName: string;
}

const UP_CHOICES: [UpAxis, string][] = [
  ['z', '+z (the assignment)'],
  ['y', '+y (OBJ files)'],
];

export function bodySource(page: BodyPage, o: BodySourceOptions): BodySource {
  const { key } = o;
  const { signal } = page;
  const p = page.p as { up?: unknown } & Record<string, unknown>;
  const fallback = o.fallback ?? 'cube';
  const save = () => page.changed(o.saveOnly ? { redraw: false } : undefined);
  let token = 0;
  let raw: Body | null = null; // as read, before the up axis
  let shownValue = '';
  let shownUp = '';
  let fileName = '';
  let note: HTMLElement | null = null;
  let busy: HTMLElement | null = null;
  let keepNote = false; // a fallback's load keeps the notice that says why
  const value = () => String(p[key]);
  const up = (): UpAxis => (p.up === 'y' ? 'y' : 'z');

  /** The source's notice; replaces its previous one ('' removes it), or is added below it. */
  function say(text: string, kind: 'error' | 'warn' | 'info' = 'error', add = false) {
    if (!add) {
      note?.remove();
      note = null;
    }
    if (!text) return;
    const el = h('div', { class: `notice ${kind}`, text });
    o.message.append(el);
    if (!add) note = el;
  }

  function fileOption(label: string | null) {
    let opt = o.select.querySelector<HTMLOptionElement>('option[value="file"]');
    if (label === null) {
      opt?.remove();
      return;
    }
    if (!opt) o.select.append((opt = h('option', { value: 'file' })));
    opt.textContent = label;
  }

  function showSelect() {
    fileOption(fileName ? `your file: ${fileName}` : null);
    const v = value();
    if (v !== 'file' || fileName) o.select.value = v;
    upSelect.value = up();
  }

  function present(restored: boolean, fresh = false) {
    shownValue = value();
    shownUp = up();
    showSelect();
    const v = shownValue;
    o.onBody(raw ? withUpAxis(raw, up()) : null, { name: v === 'file' ? fileName : v, file: v === 'file', restored, fresh });
  }

  /** Back to the fallback body after a kept file could not be shown (or when nothing is shown yet). */
  function fallBack(): Promise<void> {
    keepNote = true;
    p[key] = fallback;
    p.up = 'z';
    save();
    return load();
  }

  function load(fresh = false): Promise<void> {
    const v = value();
    if (v === 'file') {
      if (!fileName || !raw) return restore();
      present(false, fresh);
      return Promise.resolve();
    }
    const t = ++token;
    fileName = '';
    if (!isBodyName(v)) {
      raw = null;
      present(false, fresh);
      return Promise.resolve();
    }
    return loadBundledBody(v).then(
      (b) => {
        if (t !== token || signal.aborted) return;
        raw = b;
        if (!keepNote) say('');
        keepNote = false;
        present(false, fresh);
      },
      (e: unknown) => {
        if (t === token) say(`The ${v} body could not be loaded: ${String(e)}`);
      },
    );
  }

  async function restore(): Promise<void> {
    const t = ++token;
    const last = await loadLastObj(o.slot);
    if (t !== token || signal.aborted || value() !== 'file') return;
    if (!last) {
      say(`The link shows an opened file, but this browser does not keep one any more; showing the ${fallback}.`, 'warn');
      fileName = '';
      return fallBack();
    }
    return read(last.name, last.text, true);
  }

  /** A user's OBJ text: read (in the background when large), checked, shown, kept. */
  async function read(name: string, text: string, restored: boolean): Promise<void> {
    const t = ++token;
    const r = await loadObjBody(name, text, {
      signal,
      busy: (el) => {
        busy?.remove();
        busy = el;
        if (el) o.message.append(el);
      },
    });
    if (t !== token || signal.aborted) return;
    const nothingShown = !shownValue;
    const refuse = (why: string, kind: 'error' | 'info' = 'error') => {
      say(`${why}. The body was not changed.`, kind);
      if (restored || nothingShown) {
        if (restored) fileName = '';
        return fallBack();
      }
    };
    if (!r.ok) {
      return refuse('cancelled' in r ? `Reading ${name} was cancelled` : objErrorText(name, r), 'cancelled' in r ? 'info' : 'error');
    }
    const max = o.maxFaces;
    if (max && r.body.faceCount > max.count) {
      return refuse(
        `${name}: it has ${r.body.faceCount.toLocaleString('en')} triangles; this page ${max.verb} at most ${max.count.toLocaleString('en')} so that it stays responsive${max.note ?? ''}`,
      );
    }
    raw = r.body;
    fileName = name;
    p[key] = 'file';
    if (!restored) p.up = 'y'; // an opened file is taken as the OBJ convention; a kept one keeps the link's choice
    save();
    const w = r.warnings.length && !restored ? `${name}: ${r.warnings.join('; ')}.` : '';
    say(restored ? `${name}: your last file, kept in this browser.` : w || `${name} loaded.`, w ? 'warn' : 'info');
    present(restored, !restored);
    if (!restored) {
      const kept = await saveLastObj(name, text, o.slot);
      if (kept !== 'saved' && !signal.aborted && t === token) say(storeMessage(kept, name), 'warn', true);
    }
  }

  const drop = attachFileDrop(o.dropTarget, (name, text) => (o.onText ?? source.open)(name, text), {
    accept: o.picker.accept,
    maxBytes: MAX_PAGE_OBJ_BYTES,
    label: o.picker.label,
    signal,
    onError: (m) => say(m),
  });
  if (o.picker.id) drop.input.id = o.picker.id;

  const upSelect = h('select', { 'aria-label': 'up axis', id: `${o.slot}-up` });
  for (const [v, t] of UP_CHOICES) upSelect.append(h('option', { value: v, text: t }));
  upSelect.value = up();
  upSelect.addEventListener(
    'change',
    () => {
      p.up = upSelect.value;
      save();
      if (raw) present(false, true);
    },
    { signal },
  );
  const upField = h(
    'label',
    { class: 'field', title: "the file's axis that points up: +z is the assignment's eye system, +y the usual OBJ convention" },
    h('span', { text: 'up' }),
    upSelect,
  );

  const source: BodySource = {
    el: h('span', { class: 'body-source', style: 'display:contents' }, drop.picker, upField),
    input: drop.input,
    upSelect,
    open: (name, text) => void read(name, text, false),
    choose(v) {
      p[key] = v;
      if (v !== 'file') p.up = 'z';
      save();
      void load(true);
    },
    async sync() {
      if (value() === shownValue && up() === shownUp && (value() !== 'file' || fileName)) return showSelect();
      if (value() === shownValue && value() !== 'file' && raw) return present(false); // only the up axis changed
      if (value() === 'file' && fileName && raw) return present(false);
      return load();
    },
    get fileName() {
      return shownValue === 'file' ? fileName : '';
    },
  };
  return source;
}
