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
app.append(skip, h('header', {}, nav), main);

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
      };
    return { title: 'Not found', load: () => import('./labs/not-found.ts') };
  },
  (path) => {
    for (const a of nav.querySelectorAll('a'))
      a.classList.toggle('active', a.getAttribute('data-route') === path || (path === '' && a.classList.contains('home-link')));
  },
);

window.addEventListener('error', (e) => {
  const root = main.querySelector('.page') as HTMLElement | null;
  if (root) router.showError(root, e.error ?? e.message);
});
window.addEventListener('unhandledrejection', (e) => {
  const root = main.querySelector('.page') as HTMLElement | null;
  if (root) router.showError(root, e.reason);
});
router.setLabRoutes((path) => findLab(path) !== undefined);
router.start();
