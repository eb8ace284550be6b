// Save / open the polygon as its text file (vertex-file.ts): a download button, a file picker
// and drag-and-drop onto the canvas. A refused file leaves the polygon on the page as it was and
// says which line is wrong.
import { h, button } from '../../ui/dom.ts';
import { attachFileDrop } from '../../ui/file-drop.ts';
import { download } from '../../ui/download.ts';
import { parseVertexFile, formatVertexFile, MAX_FILE_BYTES, type VertexFile, type VertexFileLimits } from '../../formats/vertex-file.ts';

export interface VertexFileControls {
  el: HTMLElement;
  message: HTMLElement;
}

export function vertexFileControls(opts: {
  limits: VertexFileLimits;
  get: () => VertexFile;
  set: (f: VertexFile) => void;
  dropTarget: HTMLElement;
  signal: AbortSignal;
}): VertexFileControls {
  const message = h('p', { id: 'poly-file-msg', class: 'result', role: 'status', style: 'font-size:13px;margin:4px 0;display:none' });
  const say = (text: string, bad: boolean) => {
    message.textContent = text;
    message.classList.toggle('bad', bad);
    message.style.display = '';
  };
  const drop = attachFileDrop(
    opts.dropTarget,
    (name, text) => {
      const r = parseVertexFile(text, opts.limits);
      if (!r.ok) {
        say(`${name}, line ${r.line}: ${r.message}. Nothing was changed.`, true);
        return;
      }
      opts.set(r);
      say(
        `Opened ${name}: ${r.pts.length} vert${r.pts.length === 1 ? 'ex' : 'ices'}${r.closed ? ', closed' : ', open'}${r.test ? `, test point (${r.test[0]}, ${r.test[1]})` : ''}.`,
        false,
      );
    },
    {
      maxBytes: MAX_FILE_BYTES,
      accept: '.txt,.poly,text/plain',
      label: 'Open vertices…',
      onError: (m) => say(`${m} Nothing was changed.`, true),
      signal: opts.signal,
    },
  );
  drop.input.id = 'poly-file-input';
  drop.input.setAttribute('aria-label', 'open a vertex file');
  const save = button(
    'Save vertices',
    () => {
      download('polygon.txt', formatVertexFile(opts.get()));
      say('Saved polygon.txt (one "x y" per line, "T x y" is the test point).', false);
    },
    { id: 'poly-file-save', title: 'download the vertex list and the test point as a text file' },
  );
  const el = h(
    'div',
    { style: 'margin-top:6px' },
    save,
    ' ',
    drop.picker,
    h('span', { class: 'muted', style: 'font-size:13px', text: ' or drop a vertex file on the canvas' }),
  );
  return { el, message };
}
