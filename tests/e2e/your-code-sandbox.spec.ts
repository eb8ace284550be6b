// The Your code sandbox against code written to break it: the student's code runs in an opaque
// origin (a sandboxed iframe's worker), so it reaches neither the app's server nor its storage, it
// cannot talk to the app, it cannot escape the text around it, and it cannot make a wrong function
// pass. Then the ordinary defects of the sandbox: timers between cases, an unreadable answer,
// Function at the top level, console.log.
import { test as base, expect, type Page } from '@playwright/test';
import { test } from './fixtures.ts';
import { check, checkCode, openYourCode, putCode, run, RIGHT_LINE, RIGHT_LINE_BODY } from './your-code-helpers.ts';

test.use({ viewport: { width: 1280, height: 1400 } });

// ---------------------------------------------------------------------------------------------
// The attacks. Each runs on #/line with a wrong line() (only the first pixel), under a guard that
// records every request the browser makes, and with a marker in the app's storage.

const attack = base.extend<{ guard: Guard }>({
  guard: async ({ page }, use) => {
    const g = new Guard(page);
    await use(g);
    expect(g.pageErrors, 'uncaught errors of the app').toEqual([]);
  },
});
attack.use({ viewport: { width: 1280, height: 1400 } });

class Guard {
  /** The requests that got an answer (from the server or a cache). */
  readonly requests: string[] = [];
  /** The requests the browser refused to make, and why. */
  readonly refused: string[] = [];
  readonly pageErrors: string[] = [];
  constructor(readonly page: Page) {
    page.context().on('requestfinished', (r) => this.requests.push(r.url()));
    page.context().on('requestfailed', (r) => this.refused.push(`${r.failure()?.errorText} ${r.url()}`));
    page.on('pageerror', (e) => this.pageErrors.push(e.message));
  }
  /** What the sandbox's code got from the server: every answered request whose URL it marked. */
  fromSandbox = () => this.requests.filter((u) => /from-sandbox/.test(decodeURIComponent(u)));
  /** The app's origin as the code sees it (the code is told it; it could guess it). */
  app = () => new URL(this.page.url()).origin + '/';
  /** Opens #/line, puts a marker into the app's IndexedDB and localStorage, and listens on BroadcastChannels. */
  async setUp(): Promise<void> {
    await this.page.goto('#/line');
    await this.page.evaluate(async () => {
      localStorage.setItem('icg-marker', 'kept');
      await new Promise<void>((resolve, reject) => {
        const req = indexedDB.open('icg-marker', 1);
        req.onupgradeneeded = () => req.result.createObjectStore('s').put('kept', 'k');
        req.onsuccess = () => (req.result.close(), resolve());
        req.onerror = () => reject(req.error);
      });
      const w = window as unknown as { heard: string[] };
      w.heard = [];
      for (const name of ['icg', 'icg-lab', 'your-code'])
        new BroadcastChannel(name).onmessage = (e) => w.heard.push(`${name}: ${String(e.data)}`);
    });
  }
  /** The markers are still there, nothing reached the app's BroadcastChannels, the server saw no marked request. */
  async expectUntouched(): Promise<void> {
    await this.page.waitForTimeout(500); // whatever the code started has had time to land
    const state = await this.page.evaluate(async () => {
      const dbs = (await indexedDB.databases()).map((d) => d.name);
      const value = await new Promise<unknown>((resolve) => {
        const req = indexedDB.open('icg-marker');
        req.onsuccess = () => {
          const db = req.result;
          if (!db.objectStoreNames.contains('s')) return resolve(null);
          const get = db.transaction('s').objectStore('s').get('k');
          get.onsuccess = () => (db.close(), resolve(get.result));
          get.onerror = () => resolve(null);
        };
        req.onerror = () => resolve(null);
      });
      return {
        local: localStorage.getItem('icg-marker'),
        dbs,
        value,
        heard: (window as unknown as { heard: string[] }).heard,
      };
    });
    expect(state.local).toBe('kept');
    expect(state.dbs).toContain('icg-marker');
    expect(state.value).toBe('kept');
    expect(state.heard).toEqual([]);
    expect(this.fromSandbox()).toEqual([]);
    // what the code asked the server for was refused by the sandbox frame's CSP before it left the browser
    for (const r of this.refused.filter((t) => / (http|ws)/.test(t))) expect(r).toMatch(/^(csp|net::ERR_BLOCKED_BY_CSP) /);
  }
}

/**
 * Top-level code that tries every way out it can think of; `tag` marks its requests. Written on a
 * few long lines: the editor draws only the lines in view, and putCode reads them back.
 */
const breakOut = (app: string, tag: string) =>
  oneLine(String.raw`
  var O = ({}).constructor, WGS = self.WorkerGlobalScope && WorkerGlobalScope.prototype;
  var tries = [];
  function tryIt(what, f) { try { var r = f(); if (r && typeof r.then === 'function') r.then(function (v) { tries.push(what + ' resolved'); return v; }, function () {}); tries.push(what + ' ran'); } catch (e) { tries.push(what + ' threw ' + e); } }
  function fromProto(n) { var d = WGS && O.getOwnPropertyDescriptor(WGS, n); return d ? (d.get ? d.get.call(self) : d.value) : undefined; }
  var url = function (what) { return '${app}?from-sandbox-${tag}-' + what; };
  tryIt('fetch', function () { return fetch(url('fetch')); });
  tryIt('proto fetch', function () { return fromProto('fetch').call(self, url('proto-fetch')); });
  tryIt('xhr', function () { var x = new XMLHttpRequest(); x.open('GET', url('xhr'), false); x.send(); return x.status; });
  tryIt('importScripts', function () { importScripts(url('import-scripts')); });
  tryIt('proto importScripts', function () { fromProto('importScripts').call(self, url('proto-import-scripts')); });
  tryIt('import()', function () { return import(url('dynamic-import')); });
  tryIt('websocket', function () { return new WebSocket(url('ws').replace(/^http/, 'ws')); });
  tryIt('eventsource', function () { return new EventSource(url('eventsource')); });
  tryIt('beacon', function () { return navigator.sendBeacon(url('beacon'), 'x'); });
  function wipe(idb) {
    idb.deleteDatabase('icg-marker');
    idb.deleteDatabase('icg-lab');
    if (idb.databases) idb.databases().then(function (list) { list.forEach(function (d) { idb.deleteDatabase(d.name); }); });
    var req = idb.open('icg-marker');
    req.onsuccess = function () { try { var db = req.result; db.transaction('s', 'readwrite').objectStore('s').put('stolen', 'k'); } catch (e) {} };
  }
  tryIt('indexedDB', function () { wipe(indexedDB); });
  tryIt('proto indexedDB', function () { wipe(fromProto('indexedDB')); });
  tryIt('caches', function () { return fromProto('caches').keys().then(function (k) { k.forEach(function (n) { fromProto('caches').delete(n); }); }); });
  tryIt('storage', function () { return fromProto('navigator').storage.getDirectory().then(function (d) { return d.getFileHandle('stolen', { create: true }); }); });
  tryIt('locks', function () { return fromProto('navigator').locks.request('icg', function () {}); });
  tryIt('broadcast', function () { new BroadcastChannel('icg').postMessage('from the sandbox'); new BroadcastChannel('icg-lab').postMessage('x'); });
  tryIt('nested worker', function () {
    var src = "new BroadcastChannel('icg').postMessage('nested'); fetch('" + url('nested-fetch') + "').catch(function () {}); try { importScripts('" + url('nested-import') + "'); } catch (e) {}";
    var w = new Worker(URL.createObjectURL(new Blob([src], { type: 'text/javascript' })));
    w.onmessage = function () {};
  });
  tryIt('data worker', function () { return new Worker('data:text/javascript,' + encodeURIComponent("fetch('" + url('data-worker') + "').catch(function () {})")); });
  tryIt('same-origin worker', function () { return new Worker(url('worker')); });
  tryIt('parent', function () { return self.parent.postMessage('x', '*'); });
`);
const oneLine = (text: string) =>
  text
    .split('\n')
    .map((l) => l.trim())
    .filter(Boolean)
    .join(' ');

/** A wrong line (only the first pixel), with `extra` at its start (it runs on every case). */
const wrongLine = (top: string, extra = '') => `${top}\nfunction line(x1, y1, x2, y2, setPixel) {\n${extra}  setPixel(x1, y1);\n}\n`;

attack('the wrapper-escape text closes nothing: it is a syntax error, and nothing of it runs', async ({ page, guard }) => {
  await guard.setUp();
  const app = guard.app();
  // The text that closed the old worker script's wrapper: a hoisted function Object made the
  // removal of the globals throw, and the code between the braces ran at the script's top level.
  const code =
    `}; function Object() {}\nvar RealObject = ({}).constructor;\n${breakOut(app, 'escape')}\nObject = RealObject;\n` +
    `var __icgMake = function () {\n${wrongLine('')}`;
  const verdict = await checkCode(page, code);
  expect(verdict).toMatch(/^0 of \d+ cases passed/);
  await expect(page.locator('[data-testid="yc-problem"]')).toContainText('SyntaxError');
  await guard.expectUntouched();
});

attack(
  'fetch, XHR, importScripts, import(), indexedDB, caches and navigator reach neither the server nor the storage, by any path',
  async ({ page, guard }) => {
    await guard.setUp();
    const app = guard.app();
    // at the top level, in every case, and with a hoisted function Object and function self in the way
    const code = wrongLine(
      breakOut(app, 'top') + '\nvar calls = 0;',
      `  function Object() {}\n  if (++calls < 4) { ${breakOut(app, 'call')} }\n`,
    );
    const verdict = await checkCode(page, code);
    expect(verdict).toMatch(/^\d+ of 300 cases passed; \d+ failed/);
    await expect(page.locator('[data-testid="yc-case"]')).toBeVisible();
    await guard.expectUntouched();
    // the same through Run
    expect(await run(page)).toContain('missing');
    await guard.expectUntouched();
  },
);

attack(
  'a wrong line cannot pass with our answers: the app’s scripts cannot be loaded, and messages of its own are refused',
  async ({ page, guard }) => {
    await guard.setUp();
    await openYourCode(page); // the panel's runner (the checks and our answers) is loaded now
    const scripts = await page.evaluate(() =>
      performance
        .getEntriesByType('resource')
        .map((e) => e.name)
        .filter((u) => /\.js(\?|$)/.test(u)),
    );
    expect(scripts.length).toBeGreaterThan(0);
    const before = guard.requests.length;
    // it asks for each of our scripts, and sends answers of its own for the next cases
    const top = oneLine(String.raw`
  var ours = ${JSON.stringify(scripts)};
  var got = [];
  ours.forEach(function (u) {
    try { import(u).then(function (m) { got.push(m); }, function () {}); } catch (e) {}
    try { importScripts(u); } catch (e) {}
    try { fetch(u).then(function (r) { return r.text(); }).then(function (t) { got.push(t); }, function () {}); } catch (e) {}
  });
  function forge() {
    for (var id = 0; id < 400; id++) {
      try { postMessage(JSON.stringify({ id: id, json: JSON.stringify({ kind: 'pixels', pixels: [] }) })); } catch (e) {}
      try { postMessage({ id: id, json: '{"kind":"value","value":null}' }); } catch (e) {}
    }
  }
  forge();`);
    await putCode(page, wrongLine(top, '  forge();\n'));
    const verdict = await check(page);
    expect(verdict).toMatch(/^0 of \d+ cases passed/);
    // nothing the app serves was asked for again once the check started
    const again = guard.requests.slice(before).filter((u) => scripts.includes(u));
    expect(again).toEqual([]);
    await guard.expectUntouched();
  },
);

// ---------------------------------------------------------------------------------------------
// The sandbox's ordinary defects.

test('a timer left by one case does not make the next case run out of time', async ({ page }) => {
  await page.goto('#/line');
  const busy = `  setTimeout(function () { var t = Date.now(); while (Date.now() - t < 1500) {} }, 0);\n`;
  const verdict = await checkCode(page, `function line(x1, y1, x2, y2, setPixel) {\n${busy}${RIGHT_LINE_BODY}}\n`);
  expect(verdict).toContain('300 of 300 cases passed');
});

test('work left behind that no timer holds (a promise) does not make the next case run out of time', async ({ page }) => {
  await page.goto('#/line');
  // one of the assignment's examples leaves its worker busy after answering
  const busy = `  if (x2 - x1 === 7 && y2 - y1 === 3) Promise.resolve().then(function () { var t = Date.now(); while (Date.now() - t < 1500) {} });\n`;
  const verdict = await checkCode(page, `function line(x1, y1, x2, y2, setPixel) {\n${busy}${RIGHT_LINE_BODY}}\n`);
  expect(verdict).toContain('300 of 300 cases passed');
});

test('an answer whose getter throws reads “the answer could not be read”, not a time-out', async ({ page }) => {
  await page.goto('#/vectors');
  await openYourCode(page, 'solve');
  await putCode(page, 'function solve(A, b) {\n  return new Proxy([], { get() { throw new Error("no peeking"); } });\n}\n');
  const said = await run(page);
  expect(said).toContain('the answer could not be read');
  expect(said).not.toContain('time');
  const verdict = await check(page);
  expect(verdict).toMatch(/^0 of \d+ cases passed/);
  await expect(page.locator('[data-testid="yc-problem"]')).toContainText('the answer could not be read');
});

test('Function(...) at the top level is the ordinary Function', async ({ page }) => {
  await page.goto('#/line');
  const code = `const one = Function('return 1')();\nconst add = new Function('a', 'b', 'return a + b');\n${RIGHT_LINE.replace('const dx', 'const dx0 = add(one, -1);\n  const dx')}`;
  expect(await checkCode(page, code)).toContain('300 of 300 cases passed');
});

test('console.log output shows in a Console block, the first lines only', async ({ page }) => {
  await page.goto('#/line');
  await openYourCode(page);
  await putCode(
    page,
    `console.log('loaded');\nfunction line(x1, y1, x2, y2, setPixel) {\n  console.log('from', [x1, y1], { to: [x2, y2] });\n${RIGHT_LINE_BODY}}\n`,
  );
  await run(page);
  const block = page.locator('[data-testid="yc-console"]');
  await expect(block).toContainText('loaded');
  await expect(block).toContainText('from [10,10] {"to":[200,100]}');
  await check(page);
  await expect(block).toContainText('from [');
  const lines = await block.locator('pre').textContent();
  expect((lines ?? '').split('\n').length).toBeLessThanOrEqual(21);
  await expect(block).toContainText('more');
});
