// A text file into a page: a picker button and drag-and-drop onto a target element, with a size
// limit checked on File.size before anything is read. Problems (too large, several files, not
// readable as text) go to onError as a sentence for the page to show; nothing throws.
import { h } from './dom.ts';

export interface FileDropOptions {
  /** Largest accepted file in bytes (default 64 MB). */
  maxBytes?: number;
  /** The picker's accept attribute, e.g. ".obj,.txt". */
  accept?: string;
  /** Text of the picker button. */
  label?: string;
  /** Called with a user-readable message when a file is refused (default: a notice at the top of target). */
  onError?: (message: string) => void;
  /** Listeners are removed when it aborts (pass ctx.signal). */
  signal?: AbortSignal;
}

export interface FileDrop {
  /** The picker (a label wrapping a hidden file input): place it in the page. */
  picker: HTMLLabelElement;
  input: HTMLInputElement;
}

const mb = (b: number) => (b >= 1048576 ? `${(b / 1048576).toFixed(1)} MB` : b >= 1024 ? `${(b / 1024).toFixed(0)} kB` : `${b} bytes`);

/** Wires a file picker and drag-and-drop onto `target`; onText gets the file's name and text. */
export function attachFileDrop(target: HTMLElement, onText: (name: string, text: string) => void, opts: FileDropOptions = {}): FileDrop {
  const maxBytes = opts.maxBytes ?? 64 * 1024 * 1024;
  let shown: HTMLElement | null = null;
  const onError =
    opts.onError ??
    ((m: string) => {
      shown?.remove();
      shown = h('div', { class: 'notice error file-drop-error', role: 'alert', text: m });
      target.prepend(shown);
    });
  const accept = (name: string, text: string) => {
    shown?.remove();
    shown = null;
    onText(name, text);
  };
  const { picker, input } = filePicker(opts);
  const sig = opts.signal ? { signal: opts.signal } : {};
  const take = (files: FileList | null | undefined) => readOne(files, { maxBytes, signal: opts.signal, onError, accept });

  input.addEventListener(
    'change',
    () => {
      take(input.files);
      input.value = '';
    },
    sig,
  );
  listenDrops(target, sig, take);
  return { picker, input };
}

/** The picker: a label (reached with Tab, opened with Enter or Space) wrapping a hidden file input. */
function filePicker(opts: FileDropOptions): FileDrop {
  const input = h('input', { type: 'file', accept: opts.accept, class: 'visually-hidden' });
  const picker = h(
    'label',
    {
      class: 'file-picker',
      style:
        'display:inline-block;padding:4px 10px;border:1px solid var(--line,#d8dde4);border-radius:6px;background:#f3f6fb;cursor:pointer;font-size:14px',
    },
    h('span', { text: opts.label ?? 'Open file…' }),
    input,
  );
  picker.tabIndex = 0;
  picker.addEventListener(
    'keydown',
    (e) => {
      if (e.key === 'Enter' || e.key === ' ') {
        e.preventDefault();
        input.click();
      }
    },
    opts.signal ? { signal: opts.signal } : {},
  );
  return { picker, input };
}

/** One file of `files`, refused when there are several, it is too large or it is not text; else its text to `accept`. */
function readOne(
  files: FileList | null | undefined,
  o: { maxBytes: number; signal?: AbortSignal; onError(m: string): void; accept(name: string, text: string): void },
): void {
  const { maxBytes, onError, accept } = o;
  if (!files || files.length === 0) return;
  if (files.length > 1) {
    onError(`Drop one file at a time (${files.length} were dropped).`);
    return;
  }
  const f = files[0];
  if (f.size > maxBytes) {
    onError(`${f.name} is too large: ${mb(f.size)}, the limit is ${mb(maxBytes)}.`);
    return;
  }
  f.text().then(
    (text) => {
      if (o.signal?.aborted) return;
      if (text.includes('\u0000')) {
        onError(`${f.name} is not a text file.`);
        return;
      }
      accept(f.name, text);
    },
    () => onError(`${f.name} could not be read.`),
  );
}

/** Drag and drop onto `target`: highlighted while files are over it, the dropped files to `take`. */
function listenDrops(target: HTMLElement, sig: AddEventListenerOptions, take: (files: FileList | null | undefined) => void): void {
  let depth = 0;
  target.addEventListener(
    'dragenter',
    (e) => {
      if (hasFiles(e)) {
        e.preventDefault();
        depth++;
        target.classList.add('drop-hover');
      }
    },
    sig,
  );
  target.addEventListener(
    'dragover',
    (e) => {
      if (hasFiles(e)) {
        e.preventDefault();
        if (e.dataTransfer) e.dataTransfer.dropEffect = 'copy';
      }
    },
    sig,
  );
  target.addEventListener(
    'dragleave',
    () => {
      depth = Math.max(0, depth - 1);
      if (!depth) target.classList.remove('drop-hover');
    },
    sig,
  );
  target.addEventListener(
    'drop',
    (e) => {
      e.preventDefault();
      depth = 0;
      target.classList.remove('drop-hover');
      take(e.dataTransfer?.files);
    },
    sig,
  );
}

function hasFiles(e: DragEvent): boolean {
  const types = e.dataTransfer?.types;
  return !!types && Array.from(types).includes('Files');
}
