// The one download of the app (the page kit hands it to pages as kit.download): a blob URL on a
// temporary link (the CSP allows blob:), revoked once the browser has had time to start the download.
import { h } from './dom.ts';

/** How long a download's blob URL lives after its link was clicked (a large PNG takes a moment to start). */
const REVOKE_AFTER_MS = 5000;

/** Saves `data` as a downloaded file `fileName`; text is saved as UTF-8 of `type` (text/plain by default). */
export function download(fileName: string, data: Blob | string, type = 'text/plain'): void {
  const blob = typeof data === 'string' ? new Blob([data], { type: `${type};charset=utf-8` }) : data;
  const url = URL.createObjectURL(blob);
  const a = h('a', { href: url, download: fileName });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), REVOKE_AFTER_MS);
}
