// Two cases side by side: the one pinned (A) and the one shown now (B), with
// every input and figure that differs marked.
import { $ } from './dom.js';
import { fmt } from './format.js';
import { fieldName } from './problems.js';
import { summarize, marginText, limitText } from './told.js';

let pinned = null; // {values, summary}

export const pinnedValues = () => pinned?.values ?? null;

export function pin(values, outcome) {
  pinned = { values, summary: summarize(outcome) };
}

export function unpin() {
  pinned = null;
  $('compare').hidden = true;
}

const kts = (v) => (Number.isFinite(v) ? `${fmt(Math.round(v), 0)} kt` : '—');
const feet = (v) => (Number.isFinite(v) ? `${fmt(Math.ceil(v), 0)} ft` : '—');

// The figures compared, each [name, text of a summary].
const FIGURES = [
  ['V1', (s) => (s.takeoff?.ok ? kts(s.takeoff.v1) : 'no valid takeoff')],
  ['VR', (s) => (s.takeoff?.ok ? kts(s.takeoff.vr) : '—')],
  ['VLOF', (s) => (s.takeoff?.ok ? kts(s.takeoff.vlof) : '—')],
  ['Balanced field length', (s) => (s.takeoff?.ok ? marginText(s.takeoff.field, s.takeoff.available)?.text ?? feet(s.takeoff.field) : '—')],
  ['Engine-out climb at liftoff', (s) => (s.takeoff?.ok ? `${fmt(s.takeoff.climb, 0)} ft/min` : '—')],
  ['Field-limited takeoff weight', (s) => limitText(s.weight, s.takeoff?.limit)?.text ?? '—'],
  ['Approach speed', (s) => (s.landing?.ok ? kts(s.landing.approach) : 'no valid landing')],
  ['Total landing distance', (s) => (s.landing?.ok ? marginText(s.landing.field, s.landing.available)?.text ?? feet(s.landing.field) : '—')],
  ['Field-limited landing weight', (s) => limitText(s.weight, s.landing?.limit)?.text ?? '—'],
];

function row(body, name, a, b, kind) {
  const tr = body.insertRow();
  const differs = a !== b;
  tr.className = `${kind}${differs ? ' differs' : ''}`;
  tr.dataset.testid = 'compare-row';
  tr.dataset.differs = String(differs);
  const th = document.createElement('th');
  th.scope = 'row';
  th.textContent = name;
  if (differs) {
    const flag = document.createElement('span');
    flag.className = 'differs-flag';
    flag.textContent = 'differs';
    th.append(' ', flag);
  }
  tr.append(th);
  tr.insertCell().textContent = a;
  tr.insertCell().textContent = b;
}

const shownValue = (id, values) => {
  const e = $(id);
  const v = values[id] ?? '';
  if (e?.tagName === 'SELECT') return [...e.options].find((o) => o.value === v)?.textContent ?? v;
  return v === '' ? `default${e?.placeholder && e.placeholder !== 'required' ? ` (${e.placeholder})` : ''}` : v;
};

// The inputs where the two cases differ, then every figure.
export function renderCompare(values, outcome) {
  if (!pinned) return;
  const now = summarize(outcome);
  const table = $('compare-table');
  table.replaceChildren();
  const head = table.createTHead().insertRow();
  for (const [text, scope] of [['', 'col'], ['A: pinned', 'col'], ['B: now', 'col']]) {
    const th = document.createElement('th');
    th.scope = scope;
    if (text) th.textContent = text;
    else th.append(Object.assign(document.createElement('span'), { className: 'sr-only', textContent: 'Input or figure' }));
    head.append(th);
  }
  const body = table.createTBody();
  const ids = Object.keys(values).filter((id) => shownValue(id, pinned.values) !== shownValue(id, values));
  for (const id of ids) row(body, fieldName(id), shownValue(id, pinned.values), shownValue(id, values), 'input');
  if (!ids.length) row(body, 'Inputs', 'the same', 'the same', 'input');
  for (const [name, text] of FIGURES) row(body, name, text(pinned.summary), text(now), 'figure');
  $('compare').hidden = false;
}
