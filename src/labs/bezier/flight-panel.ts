// The "Camera flight" section: the camera view and its status, the transport (play, t, speed,
// loop), what moves along the curve and where the other one stays, and the body: a bundled one or
// the user's OBJ file, through the body source of labs 4–7 (src/ui/body-source.ts).
import { BODY_NAMES } from '../../geometry/bodies.ts';
import { normalizeBody } from '../../geometry/body.ts';
import { h, button } from '../../ui/dom.ts';
import { bodySource, type BodySource } from '../../ui/body-source.ts';
import { MAX_COORD, type BezierKit } from './params.ts';
import type { Flight } from './flight.ts';

export interface FlightPanel {
  element: HTMLElement;
  source: BodySource;
  /** Shows t on the slider and beside it (after the flight's frame moved it). */
  showT(): void;
}

/** `onBody`: a new body is shown (the editors draw its edges). */
export function flightPanel(kit: BezierKit, flight: Flight, onBody: () => void): FlightPanel {
  const p = kit.p;
  const element = h('section', { class: 'panel', id: 'flight' });
  const playBtn = button('Play', () => flight.toggle(), { id: 'play', class: 'primary' });
  flight.onPlay = (on) => {
    playBtn.textContent = on ? 'Pause' : 'Play';
    playBtn.setAttribute('aria-pressed', on ? 'true' : 'false');
  };
  const scrub = h('input', { type: 'range', min: '0', max: '1', step: '0.001', id: 't', 'aria-label': 't' });
  const tOut = h('output', { class: 'mono', id: 't-value' });
  scrub.addEventListener('input', () => flight.setT(Number(scrub.value)), { signal: kit.signal });
  const showT = () => {
    scrub.value = String(p.t);
    tOut.textContent = `t = ${p.t.toFixed(3)}`;
  };

  const fixedFields = (key: 'gaze' | 'eye', label: string) =>
    kit.vector(key, { id: (_, i) => `${key}${i}`, caption: label, class: 'fixed-point', width: '4.5em', min: -MAX_COORD, max: MAX_COORD })
      .el;

  const bodySelect = kit.select('body', 'body', BODY_NAMES);
  const bodyMessage = h('div', { id: 'bezier-body-message' });
  const source = bodySource(kit, {
    key: 'body',
    select: bodySelect.input,
    dropTarget: element,
    picker: { label: 'Open an OBJ body…', accept: '.obj' },
    message: bodyMessage,
    slot: 'bezier',
    onBody: (b, info) => {
      if (!b) return;
      const restored = info.restored ? 'your last file, kept in this browser' : 'opened';
      flight.setBody(normalizeBody(b), info.file ? `${info.name} (${restored})` : info.name);
      onBody();
    },
  });
  bodySelect.input.addEventListener('change', () => source.choose(bodySelect.input.value), { signal: kit.signal });

  element.append(
    h('h2', { text: 'Camera flight' }),
    flight.view.element,
    bodyMessage,
    flight.status,
    h('div', { class: 'transport' }, playBtn, h('label', { class: 'field' }, h('span', { text: 't' }), scrub), tOut),
    h(
      'div',
      {},
      kit.number('speed', 'speed (t per second)', { min: 0.005, max: 1, id: 'speed' }).el,
      kit.check('loop', 'loop').el,
      kit.select('moving', 'moves along the curve', [
        ['eye', 'the eye'],
        ['gaze', 'the gaze'],
      ]).el,
      kit.check('path', 'show the path').el,
    ),
    fixedFields('gaze', 'gaze while the eye moves'),
    fixedFields('eye', 'eye while the gaze moves'),
    h('div', { class: 'body-row' }, bodySelect.el, source.el, h('span', { class: 'muted', text: 'or drop an .obj here' })),
  );
  return { element, source, showT };
}
