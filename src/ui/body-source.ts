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
  return new Source(page, o);
}

class Source implements BodySource {
  readonly el: HTMLElement;
  readonly input: HTMLInputElement;
  readonly upSelect: HTMLSelectElement;
  private readonly p: { up?: unknown } & Record<string, unknown>;
  private readonly page: BodyPage;
  private readonly o: BodySourceOptions;
  private readonly fallback: BodyName;
  private token = 0;
  private raw: Body | null = null; // as read, before the up axis
  private shownValue = '';
  private shownUp = '';
  private file = ''; // the user's file's name while one is read
  private note: HTMLElement | null = null;
  private busy: HTMLElement | null = null;
  private keepNote = false; // a fallback's load keeps the notice that says why

  constructor(page: BodyPage, o: BodySourceOptions) {
    this.page = page;
    this.o = o;
    this.p = page.p as { up?: unknown } & Record<string, unknown>;
    this.fallback = o.fallback ?? 'cube';
    const drop = attachFileDrop(o.dropTarget, (name, text) => (o.onText ?? ((n, t) => this.open(n, t)))(name, text), {
      accept: o.picker.accept,
      maxBytes: MAX_PAGE_OBJ_BYTES,
      label: o.picker.label,
      signal: page.signal,
      onError: (m) => this.say(m),
    });
    if (o.picker.id) drop.input.id = o.picker.id;
    this.input = drop.input;
    this.upSelect = this.makeUpSelect();
    const upField = h(
      'label',
      { class: 'field', title: "the file's axis that points up: +z is the assignment's eye system, +y the usual OBJ convention" },
      h('span', { text: 'up' }),
      this.upSelect,
    );
    this.el = h('span', { class: 'body-source', style: 'display:contents' }, drop.picker, upField);
  }

  /** The up-axis choice: a change turns the body shown. */
  private makeUpSelect() {
    const upSelect = h('select', { 'aria-label': 'up axis', id: `${this.o.slot}-up` });
    for (const [v, t] of UP_CHOICES) upSelect.append(h('option', { value: v, text: t }));
    upSelect.value = this.up();
    const changed = () => {
      this.p.up = upSelect.value;
      this.save();
      if (this.raw) this.present(false, true);
    };
    upSelect.addEventListener('change', changed, { signal: this.page.signal });
    return upSelect;
  }

  get fileName() {
    return this.shownValue === 'file' ? this.file : '';
  }

  open(name: string, text: string) {
    void this.read(name, text, false);
  }

  choose(v: string) {
    this.p[this.o.key] = v;
    if (v !== 'file') this.p.up = 'z';
    this.save();
    void this.load(true);
  }

  async sync() {
    const { shownValue, shownUp, file, raw } = this;
    const value = this.value();
    if (value === shownValue && this.up() === shownUp && (value !== 'file' || file)) return this.showSelect();
    if (value === shownValue && value !== 'file' && raw) return this.present(false); // only the up axis changed
    if (value === 'file' && file && raw) return this.present(false);
    return this.load();
  }

  /** The page's select's value: a bundled body's name, "file", or what the page handles. */
  private value() {
    return String(this.p[this.o.key]);
  }

  /** The up axis the parameters say. */
  private up(): UpAxis {
    return this.p.up === 'y' ? 'y' : 'z';
  }

  /** Saves the parameters (no redraw when the page draws from onBody only). */
  private save() {
    this.page.changed(this.o.saveOnly ? { redraw: false } : undefined);
  }

  /** The source's notice; replaces its previous one ('' removes it), or is added below it. */
  private say(text: string, kind: 'error' | 'warn' | 'info' = 'error', add = false) {
    if (!add) {
      this.note?.remove();
      this.note = null;
    }
    if (!text) return;
    const el = h('div', { class: `notice ${kind}`, text });
    this.o.message.append(el);
    if (!add) this.note = el;
  }

  /** The select's "your file: NAME" option (null removes it). */
  private fileOption(label: string | null) {
    const select = this.o.select;
    let opt = select.querySelector<HTMLOptionElement>('option[value="file"]');
    if (label === null) {
      opt?.remove();
      return;
    }
    if (!opt) select.append((opt = h('option', { value: 'file' })));
    opt.textContent = label;
  }

  /** The select and the up axis show the parameters. */
  private showSelect() {
    this.fileOption(this.file ? `your file: ${this.file}` : null);
    const v = this.value();
    if (v !== 'file' || this.file) this.o.select.value = v;
    this.upSelect.value = this.up();
  }

  /** Hands the body read (turned by the up axis) to the page. */
  private present(restored: boolean, fresh = false) {
    this.shownValue = this.value();
    this.shownUp = this.up();
    this.showSelect();
    const v = this.shownValue;
    const body = this.raw ? withUpAxis(this.raw, this.up()) : null;
    this.o.onBody(body, { name: v === 'file' ? this.file : v, file: v === 'file', restored, fresh });
  }

  /** Back to the fallback body after a kept file could not be shown (or when nothing is shown yet). */
  private fallBack(): Promise<void> {
    this.keepNote = true;
    this.p[this.o.key] = this.fallback;
    this.p.up = 'z';
    this.save();
    return this.load();
  }

  /** Shows what the select's value says: the file read, the kept file, a bundled body, or no body. */
  private load(fresh = false): Promise<void> {
    const v = this.value();
    if (v === 'file') {
      if (!this.file || !this.raw) return this.restore();
      this.present(false, fresh);
      return Promise.resolve();
    }
    const t = ++this.token;
    this.file = '';
    if (!isBodyName(v)) {
      this.raw = null;
      this.present(false, fresh);
      return Promise.resolve();
    }
    return loadBundledBody(v).then(
      (b) => {
        if (t !== this.token || this.page.signal.aborted) return;
        this.raw = b;
        if (!this.keepNote) this.say('');
        this.keepNote = false;
        this.present(false, fresh);
      },
      (e: unknown) => {
        if (t === this.token) this.say(`The ${v} body could not be loaded: ${String(e)}`);
      },
    );
  }

  /** The file kept in IndexedDB, read again (or the fallback when there is none). */
  private async restore(): Promise<void> {
    const t = ++this.token;
    const last = await loadLastObj(this.o.slot);
    if (t !== this.token || this.page.signal.aborted || this.value() !== 'file') return;
    if (!last) {
      this.say(`The link shows an opened file, but this browser does not keep one any more; showing the ${this.fallback}.`, 'warn');
      this.file = '';
      return this.fallBack();
    }
    return this.read(last.name, last.text, true);
  }

  /** A user's OBJ text: read (in the background when large), checked, shown, kept. */
  private async read(name: string, text: string, restored: boolean): Promise<void> {
    const { o, page } = this;
    const t = ++this.token;
    const r = await loadObjBody(name, text, {
      signal: page.signal,
      busy: (el) => {
        this.busy?.remove();
        this.busy = el;
        if (el) o.message.append(el);
      },
    });
    if (t !== this.token || page.signal.aborted) return;
    const refused = this.refusal(name, r);
    if (refused || !r.ok) {
      this.say(`${refused!.why}. The body was not changed.`, refused!.kind);
      if (restored || !this.shownValue) {
        if (restored) this.file = '';
        return this.fallBack();
      }
      return;
    }
    this.raw = r.body;
    this.file = name;
    this.p[o.key] = 'file';
    if (!restored) this.p.up = 'y'; // an opened file is taken as the OBJ convention; a kept one keeps the link's choice
    this.save();
    const w = r.warnings.length && !restored ? `${name}: ${r.warnings.join('; ')}.` : '';
    this.say(restored ? `${name}: your last file, kept in this browser.` : w || `${name} loaded.`, w ? 'warn' : 'info');
    this.present(restored, !restored);
    if (!restored) {
      const kept = await saveLastObj(name, text, o.slot);
      if (kept !== 'saved' && !page.signal.aborted && t === this.token) this.say(storeMessage(kept, name), 'warn', true);
    }
  }

  /** Why a file read is not shown (cancelled, unreadable, too many triangles), or null when it is shown. */
  private refusal(name: string, r: Awaited<ReturnType<typeof loadObjBody>>): { why: string; kind: 'error' | 'info' } | null {
    if (!r.ok)
      return 'cancelled' in r ? { why: `Reading ${name} was cancelled`, kind: 'info' } : { why: objErrorText(name, r), kind: 'error' };
    const max = this.o.maxFaces;
    if (max && r.body.faceCount > max.count)
      return {
        why: `${name}: it has ${r.body.faceCount.toLocaleString('en')} triangles; this page ${max.verb} at most ${max.count.toLocaleString('en')} so that it stays responsive${max.note ?? ''}`,
        kind: 'error',
      };
    return null;
  }
}
