// A select of bundled bodies that can also show "the user's file": while a file is shown it gets
// an extra option (value "file") that is selected, so choosing any bundled body is a change again.
import { h } from './dom.ts';

export function fileOption(sel: HTMLSelectElement, label: string | null): void {
  let o = sel.querySelector<HTMLOptionElement>('option[value="file"]');
  if (label === null) {
    o?.remove();
    return;
  }
  if (!o) {
    o = h('option', { value: 'file' });
    sel.append(o);
  }
  o.textContent = label;
  sel.value = 'file';
}
