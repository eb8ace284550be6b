// A code editor for the "Your code" panel: CodeMirror 6 with JavaScript highlighting and line
// numbers, bundled (no network). Tab indents; Escape and then Tab leaves the editor (CodeMirror's
// tab-focus mode, as its indentWithTab docs ask), and Ctrl-M turns Tab-moves-focus on for good.
import { EditorView, basicSetup } from 'codemirror';
import { keymap } from '@codemirror/view';
import { indentWithTab, temporarilySetTabFocusMode } from '@codemirror/commands';
import { Prec } from '@codemirror/state';
import { javascript } from '@codemirror/lang-javascript';

export interface CodeEditor {
  el: HTMLElement;
  getValue(): string;
  /** Replaces the whole text (not reported to onChange: only what the user types is). */
  setValue(text: string): void;
  onChange(fn: (text: string) => void): void;
  focus(): void;
  destroy(): void;
}

export function codeEditor(doc: string, opts: { label?: string; describedBy?: string } = {}): CodeEditor {
  const listeners: ((text: string) => void)[] = [];
  let quiet = false;
  const el = document.createElement('div');
  el.className = 'code-editor';
  // tabindex: the editable text is focusable anyway; saying so lets checkers see that the scroller around it is reachable
  const attrs: Record<string, string> = { 'aria-label': opts.label ?? 'your code', tabindex: '0' };
  if (opts.describedBy) attrs['aria-describedby'] = opts.describedBy;
  const view = new EditorView({
    doc,
    parent: el,
    extensions: [
      basicSetup,
      javascript(),
      EditorView.lineWrapping, // the starters' long comment lines stay readable without scrolling sideways
      keymap.of([indentWithTab]),
      // Escape first: the next Tab (within two seconds) moves the focus instead of indenting.
      Prec.high(keymap.of([{ key: 'Escape', run: temporarilySetTabFocusMode }])),
      EditorView.contentAttributes.of(attrs),
      EditorView.updateListener.of((u) => {
        if (!u.docChanged || quiet) return;
        const text = u.state.doc.toString();
        for (const fn of listeners) fn(text);
      }),
    ],
  });
  return {
    el,
    getValue: () => view.state.doc.toString(),
    setValue(text) {
      quiet = true;
      try {
        view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
      } finally {
        quiet = false;
      }
    },
    onChange: (fn) => listeners.push(fn),
    focus: () => view.focus(),
    destroy: () => view.destroy(),
  };
}
