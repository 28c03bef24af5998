// Two cases side by side: the one pinned (A) and the one shown now (B), with
// every input and figure that differs marked. The distances show in the
// length unit chosen (the TOLD card's rounding: needed up, margins down, in
// the unit shown); speeds stay in kt and the climb in ft/min.
import { $ } from './dom.js';
import { fmt } from './format.js';
import { fieldName } from './problems.js';
import { summarize, limitText } from './told.js';
import { knots, needed, marginText } from './told-parts.js';
import { isPreference } from './scenario.js';
import { shownTextOf, lengthUnit } from './units.js';

let pinned = null; // {values, summary}

export const pinnedValues = () => pinned?.values ?? null;

export function pin(values, outcome) {
  pinned = { values, summary: summarize(outcome) };
}

export function unpin() {
  pinned = null;
  $('compare').hidden = true;
}

const far25 = (phase, pick) => (s) => (s[phase]?.far25 ? (s[phase].ok ? pick(s[phase].far25) : '—') : 'not far-25');
const distance = (v) => needed(v, lengthUnit());
const field = (f) => marginText(f.field, f.available, 'available', lengthUnit())?.text ?? distance(f.field);
const hasFar25 = (phase) => (s) => Boolean(s[phase]?.far25);

// The figures compared, each [name, text of a summary, whether a case has it (shown when either has; always without)].
const FIGURES = [
  ['V1', (s) => (s.takeoff?.ok ? knots(s.takeoff.v1) : 'no valid takeoff')],
  ['VR', (s) => (s.takeoff?.ok ? knots(s.takeoff.vr) : '—')],
  ['VLOF', (s) => (s.takeoff?.ok ? knots(s.takeoff.vlof) : '—')],
  ['S1 decision speed (TOLD card)', (s) => (!s.told ? 'no TOLD card' : s.told.takeoff.decision.s1 ? `${s.told.takeoff.decision.s1.card_kt} kt` : 'none'), (s) => Boolean(s.told)],
  ['Balanced field length', (s) => (s.takeoff?.ok ? field(s.takeoff) : '—')],
  ['far-25 takeoff distance', far25('takeoff', (f) => distance(f.takeoff_distance?.distance_ft)), hasFar25('takeoff')],
  ['far-25 accelerate-stop distance', far25('takeoff', (f) => distance(f.accelerate_stop?.distance_ft)), hasFar25('takeoff')],
  ['Engine-out climb at liftoff', (s) => (s.takeoff?.ok ? `${fmt(s.takeoff.climb, 0)} ft/min` : '—')],
  ['Field-limited takeoff weight', (s) => limitText(s.weight, s.takeoff?.limit)?.text ?? '—'],
  ['Approach speed', (s) => (s.landing?.ok ? knots(s.landing.approach) : 'no valid landing')],
  ['Total landing distance', (s) => (s.landing?.ok ? field(s.landing) : '—')],
  ['far-25 required landing distance', far25('landing', (f) => distance(f.required_landing_distance_ft)), hasFar25('landing')],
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

// An input's value as the form would show it (a choice's words, a quantity in the unit shown).
const shownValue = (id, values) => {
  const e = $(id);
  const v = values[id] ?? '';
  if (e?.tagName === 'SELECT') return [...e.options].find((o) => o.value === v)?.textContent ?? v;
  return v === '' ? `default${e?.placeholder && e.placeholder !== 'required' ? ` (${e.placeholder})` : ''}` : shownTextOf(id, v);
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
  const ids = Object.keys(values).filter((id) => !isPreference(id) && shownValue(id, pinned.values) !== shownValue(id, values));
  for (const id of ids) row(body, fieldName(id), shownValue(id, pinned.values), shownValue(id, values), 'input');
  if (!ids.length) row(body, 'Inputs', 'the same', 'the same', 'input');
  for (const [name, text, has] of FIGURES)
    if (!has || has(pinned.summary) || has(now)) row(body, name, text(pinned.summary), text(now), 'figure');
  $('compare').hidden = false;
}
