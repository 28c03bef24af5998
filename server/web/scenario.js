// The case in the URL: each input that differs from how the page starts, so a
// reload or a pasted link brings back the same case (and runs it). A case
// pinned for comparison rides along as `pin`, in the same form. Values are
// in the API's units whatever units the page shows (`u-` controls, which
// ride along too but are no part of the case).
import { $ } from './dom.js';
import { syncVisibility } from './fields.js';
import { apiText, setApiText } from './units.js';

const controls = () => [...$('inputs').elements].filter((e) => e.id && e.type !== 'file' && e.tagName !== 'BUTTON');
let start = {};

// Call once the form is built: what "unchanged" means.
export function rememberStart() {
  start = formValues();
}

export const formValues = () => Object.fromEntries(controls().map((e) => [e.id, apiText(e.id)]));

// The units shown are a preference, not an input of the case.
export const isPreference = (id) => id.startsWith('u-');
export const caseOnly = (values) => Object.fromEntries(Object.entries(values).filter(([id]) => !isPreference(id)));

function query(values) {
  const q = new URLSearchParams();
  for (const [id, v] of Object.entries(values)) if (v !== (start[id] ?? '')) q.set(id, v);
  return q;
}

export function linkTo(values, pinned) {
  const q = query(values);
  if (pinned) q.set('pin', query(pinned).toString());
  const text = q.toString();
  return `${location.origin}${location.pathname}${text ? `?${text}` : ''}`;
}

export function writeUrl(values, pinned) {
  const link = linkTo(values, pinned);
  if (link !== location.href) history.replaceState(null, '', link);
}

// The URL's case and pinned case as whole sets of values, or null when it names none.
export function readUrl() {
  const q = new URLSearchParams(location.search);
  const own = (params) => {
    const values = { ...start };
    let any = false;
    for (const [id, v] of params) if (id in start) {
      values[id] = v;
      any = true;
    }
    return any ? values : null;
  };
  const pin = q.get('pin');
  q.delete('pin');
  return { values: own(q), pinned: pin !== null ? own(new URLSearchParams(pin)) || { ...start } : null };
}

// Puts a set of values into the form (the units first, which the others are
// shown in); an aircraft the list lacks is added as a stored one.
export function applyValues(values, addAircraft) {
  const all = controls();
  for (const e of [...all.filter((c) => isPreference(c.id)), ...all.filter((c) => !isPreference(c.id))]) {
    const v = values[e.id] ?? '';
    if ((e.id === 'aircraft' || e.id === 'landing-aircraft') && v && ![...e.options].some((o) => o.value === v)) addAircraft(v);
    setApiText(e.id, v);
  }
  syncVisibility();
}
