// The app shell: header with the lab list, the router, and a guard that turns uncaught errors in
// a page into its error panel.
import './style.css';
import { labs, findLab } from './labs/index.ts';
import { Router } from './app/router.ts';
import { h } from './ui/dom.ts';
import { helpPanel } from './ui/help-panel.ts';

const app = document.getElementById('app')!;
const nav = h('nav', { class: 'labs-nav', 'aria-label': 'labs' });
nav.append(h('a', { href: '#/', class: 'home-link', text: 'ICG Lab' }));
for (const l of labs)
  nav.append(h('a', { href: `#/${l.id}`, 'data-route': l.id, title: l.title, text: `${l.lab} ${l.title.split(/[ ,]/)[0]}` }));
const main = h('main', { id: 'main', tabindex: -1 });
// the first Tab stop: past the header's nine links to the page (the hash is the router's, so the link only moves the focus)
const skip = h('a', { href: '#main', class: 'skip-link', text: 'Skip to content' });
skip.addEventListener('click', (e) => {
  e.preventDefault();
  main.focus();
});
const header = h('header', {}, nav);
app.append(skip, header, main);
// the sticky header's height, for what a page keeps in view below it (a sticky panel): no page measures the shell
new ResizeObserver(() =>
  document.documentElement.style.setProperty('--app-header-height', `${Math.round(header.getBoundingClientRect().height)}px`),
).observe(header);

const router = new Router(
  main,
  (path) => {
    if (path === '') return { title: 'Home', load: () => import('./labs/home.ts') };
    const lab = findLab(path);
    if (lab)
      return {
        title: `Lab ${lab.lab}: ${lab.title}`,
        load: lab.load,
        help: helpPanel(`lab ${lab.lab}, ${lab.title.toLowerCase()}`, lab.help, lab.keys),
        header: { heading: lab.heading, lead: lab.lead },
      };
    return { title: 'Not found', load: () => import('./labs/not-found.ts') };
  },
  (path) => {
    for (const a of nav.querySelectorAll('a'))
      a.classList.toggle('active', a.getAttribute('data-route') === path || (path === '' && a.classList.contains('home-link')));
    // a narrow window's nav is one line that scrolls sideways: the current lab in its middle
    const on = nav.querySelector<HTMLElement>('a.active');
    if (on && nav.scrollWidth > nav.clientWidth) nav.scrollLeft = on.offsetLeft - (nav.clientWidth - on.offsetWidth) / 2;
  },
);

window.addEventListener('error', (e) => router.fail(e.error ?? e.message));
window.addEventListener('unhandledrejection', (e) => router.fail(e.reason));
router.setLabRoutes((path) => findLab(path) !== undefined);
router.start();
