// What the TOLD card's blocks are made of: elements, label/value pairs, a
// block with its title, and the card's rounding of the page's own figures
// (speeds to the nearest knot, distances the aircraft needs up to the foot,
// margins and weight limits down). The server's TOLD card comes rounded
// (`card_kt`, `card_ft`) and is printed as it comes. A distance is given in ft
// and shown in `unit` ({of: ft -> the unit shown, name}): ft on the TOLD card,
// the unit chosen on the result cards, rounded in the unit shown.
import { fmt } from './format.js';

export const FEET = { of: (v) => v, name: 'ft' };

export const whole = (v) => fmt(v, 0);
export const knots = (v) => (Number.isFinite(v) ? `${whole(Math.round(v))} kt` : '—');
export const needed = (v, unit = FEET) => (Number.isFinite(v) ? `${whole(Math.ceil(unit.of(v)))} ${unit.name}` : '—');
export const down = (v) => Math.floor(v + 1e-9);

export function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  return e;
}

// A row of label/value pairs: [label, value, testid, state ('good', 'bad' or '')].
export function pairs(list, testPrefix) {
  const dl = el('dl', 'told-pairs');
  for (const [label, value, testid, state] of list) {
    const d = el('div', state ? `told-pair ${state}` : 'told-pair');
    const v = el('dd', '', value);
    if (testid) v.dataset.testid = `${testPrefix}-${testid}`;
    d.append(el('dt', '', label), v);
    dl.append(d);
  }
  return dl;
}

// One pair from a figure's [text, state]: [label, text, testid, state].
export const row = (label, testid, [text, state = '']) => [label, text, testid, state];

export function block(title, testid) {
  const s = el('section', 'told-block');
  s.dataset.testid = testid;
  s.append(el('h3', '', title));
  return s;
}

// A phase without a valid answer: no figure, and why.
export function failedLine(phase, text) {
  const p = el('p', 'told-failed', `NO VALID ${phase.toUpperCase()}: ${text}`);
  p.dataset.testid = `told-${phase}-failed`;
  return p;
}

// A margin in words: "794 ft to spare" (rounded down), or "406 ft too long" (rounded up).
export function marginWords(margin, unit = FEET) {
  const m = unit.of(margin);
  return m >= 0 ? `${whole(down(m))} ${unit.name} to spare` : `${whole(Math.ceil(-m))} ${unit.name} too long`;
}

// "2,406 ft of 3,200 ft available: 794 ft to spare", or how far it is over.
export function marginText(field, available, name = 'available', unit = FEET) {
  if (!Number.isFinite(available) || !Number.isFinite(field)) return null;
  const margin = available - field;
  return { fits: margin >= 0, text: `${needed(field, unit)} of ${whole(unit.of(available))} ${unit.name} ${name}: ${marginWords(margin, unit)}`, margin };
}
