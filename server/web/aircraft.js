// The aircraft list, uploads of definitions and decks, and a deck's runs.
import { $ } from './dom.js';
import { fmt, kt, ft } from './format.js';
import { ApiProblem, api } from './http.js';
import { clearProblems, showProblem } from './problems.js';
import { syncVisibility } from './fields.js';
import { setApiText } from './units.js';
import { PHASES } from './phases.js';
import { STATUS_OK } from './results.js';

export const SAMPLE_ID = 'milstol-1973-sample';

// ---------------------------------------------------------------- aircraft
const aircraftNames = new Map();
const deckAircraft = new Map(); // aircraft id -> what deck run it came from, in words

// Adds an aircraft to both choices: the takeoff's and the landing's (which defaults to the takeoff's).
function addAircraftOption(id, label) {
  for (const sel of [$('aircraft'), $('landing-aircraft')]) {
    const opt = [...sel.options].find((o) => o.value === id);
    if (!opt) sel.add(new Option(label, id));
    else if (label) opt.textContent = label;
  }
  aircraftNames.set(id, label);
}

// An aircraft a link names that the list does not hold (yet): the server may still store it.
export function ensureAircraft(id) {
  if (!aircraftNames.has(id)) addAircraftOption(id, `Stored ${id.slice(0, 12)}…`);
}

// Says which deck runs' aircraft the case flies, or nothing when it flies none.
export function describeAircraft() {
  const takeoff = $('aircraft').value;
  const landing = $('landing-aircraft').value || takeoff;
  const said = [];
  if (deckAircraft.has(takeoff)) said.push(`Takeoff: ${deckAircraft.get(takeoff)} (${takeoff}).`);
  if (deckAircraft.has(landing)) said.push(`Landing: ${deckAircraft.get(landing)} (${landing}).`);
  else if (landing !== takeoff) said.push(`Landing: ${aircraftNames.get(landing) || landing}.`);
  $('aircraft-note').textContent = said.join(' ');
}

export async function loadAircraftList() {
  try {
    const list = await api('GET', '/v1/aircraft');
    for (const a of list.builtin || []) addAircraftOption(a.id, `${a.name} (built in)`);
    for (const id of (list.stored || []).slice(0, 20)) {
      if (aircraftNames.has(id)) continue;
      addAircraftOption(id, `Stored ${id.slice(0, 12)}…`);
      api('GET', `/v1/aircraft/${encodeURIComponent(id)}`)
        .then((def) => def && def.name && addAircraftOption(id, `${def.name} (stored ${id.slice(0, 8)})`))
        .catch(() => {});
    }
    if (![...$('aircraft').options].length) addAircraftOption(SAMPLE_ID, SAMPLE_ID);
    $('aircraft').value = SAMPLE_ID;
  } catch (e) {
    addAircraftOption(SAMPLE_ID, SAMPLE_ID);
    $('aircraft').value = SAMPLE_ID;
    if (e instanceof ApiProblem) showProblem('aircraft', e.problem);
  }
}

export async function uploadAircraft(file) {
  clearProblems();
  const text = await file.text();
  let name = file.name;
  try {
    name = JSON.parse(text).name || file.name;
  } catch {
    /* the server says what is wrong */
  }
  try {
    const r = await api('POST', '/v1/aircraft', text);
    addAircraftOption(r.id, `${name} (uploaded)`);
    selectAircraft(r.id, '');
    $('aircraft-note').textContent = `${file.name}: ${r.created ? 'stored' : 'already stored'} as ${r.id}.`;
  } catch (e) {
    if (!(e instanceof ApiProblem)) throw e;
    $('aircraft-note').textContent = '';
    showProblem('aircraft-upload', e.problem);
  }
}

export async function uploadDeck(file) {
  clearProblems();
  const text = await file.text();
  const section = $('deck-results');
  try {
    const r = await api('POST', '/v1/decks', text, 'text/plain');
    renderDeck(file.name, r);
  } catch (e) {
    if (!(e instanceof ApiProblem)) throw e;
    section.hidden = true;
    showProblem('deck', e.problem);
  }
}

// Sets the takeoff aircraft and the landing's ('' for the same), as a person would.
export function selectAircraft(takeoff, landing) {
  $('aircraft').value = takeoff;
  $('landing-aircraft').value = landing;
  $('aircraft').dispatchEvent(new Event('input', { bubbles: true }));
  describeAircraft();
}

function deckButton(text, testid, onClick) {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.dataset.testid = testid;
  b.addEventListener('click', onClick);
  return b;
}

function renderDeck(fileName, deck) {
  const section = $('deck-results');
  section.replaceChildren();
  const head = document.createElement('header');
  const h = document.createElement('h2');
  h.textContent = `Deck ${fileName}`;
  const close = deckButton('Close', 'close-deck', () => (section.hidden = true));
  close.className = 'link';
  head.append(h, close);
  const sub = document.createElement('p');
  sub.className = 'note';
  sub.textContent = [deck.engine_id, ...(deck.titles || [])].map((s) => (s || '').trim()).filter(Boolean).join(' — ');
  section.append(head, sub);
  const title = (deck.titles && deck.titles[0] ? deck.titles[0].trim() : '') || fileName;
  const runs = deck.runs || [];
  const first = (kind) => runs.find((r) => r.kind === kind);
  if (first('takeoff') && first('landing')) {
    const both = deckButton("Use this deck's takeoff and landing runs", 'use-deck', () => useDeck(first('takeoff'), first('landing'), title));
    both.className = 'primary';
    section.append(both);
  }
  runs.forEach((run, i) => {
    const where = `${title}: ${run.kind} run, line ${run.line}`;
    addAircraftOption(run.aircraft_id, `Deck ${where}`);
    deckAircraft.set(run.aircraft_id, `the ${run.kind} run of deck "${title}", line ${run.line}`);
    const block = document.createElement('div');
    block.className = 'deck-run';
    block.dataset.testid = 'deck-run';
    const bar = document.createElement('div');
    bar.className = 'deck-run-head';
    const t = document.createElement('strong');
    t.textContent = `Run ${i + 1}: ${run.kind}, deck line ${run.line}`;
    const id = document.createElement('code');
    id.textContent = run.aircraft_id;
    bar.append(t, id, deckButton(`Use for the ${run.kind}`, 'use-deck-aircraft', () => useDeckRun(run)));
    block.append(bar, deckTable(run));
    section.append(block);
  });
  section.hidden = false;
}

// A deck run's cases as the 1973 program printed them, in a table that scrolls inside itself.
function deckTable(run) {
  const takeoff = run.kind === 'takeoff';
  const cols = takeoff
    ? ['Weight (lb)', 'Altitude (ft)', 'Atmosphere', 'Status', 'V1 (kt)', 'VR (kt)', 'VLOF (kt)', 'Balanced field (ft)']
    : ['Weight (lb)', 'Altitude (ft)', 'Atmosphere', 'Status', 'Approach (kt)', 'Stall (kt)', 'Air (ft)', 'Total (ft)'];
  const table = document.createElement('table');
  table.className = 'grid-table';
  const headRow = table.createTHead().insertRow();
  for (const c of cols) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = c;
    headRow.append(th);
  }
  const body = table.createTBody();
  for (const c of run.cases || []) {
    const r = takeoff ? c.takeoff : c.landing;
    const ok = STATUS_OK.has(r.status);
    const v = (f, x) => (ok ? f(x) : '—');
    const cells = takeoff
      ? [fmt(c.weight_lb, 0), fmt(c.runway_altitude_ft, 0), atmText(c.atmosphere), words(r.status), v(kt, r.v1_kt), v(kt, r.vr_kt), v(kt, r.vlof_kt), v(ft, r.balanced_field_length_ft)]
      : [fmt(c.weight_lb, 0), fmt(c.runway_altitude_ft, 0), atmText(c.atmosphere), words(r.status), v(kt, r.approach_speed_kt), v(kt, r.stall_speed_kt), v(ft, r.air_distance_ft), v(ft, r.total_distance_ft)];
    const tr = body.insertRow();
    for (const text of cells) tr.insertCell().textContent = text;
  }
  const scroll = document.createElement('div');
  scroll.className = 'table-scroll';
  scroll.tabIndex = 0;
  scroll.setAttribute('role', 'region');
  scroll.setAttribute('aria-label', `${run.kind} run, deck line ${run.line}`);
  scroll.append(table);
  return scroll;
}

const words = (s) => String(s || '').replaceAll('_', ' ');

function atmText(a) {
  if (!a) return '';
  return a.day === 'temperature' ? `${a.temperature_F} °F` : a.day;
}

function setValue(id, v) {
  setApiText(id, v ?? '');
}

// A run's ground rules into its phase's fields (a rule the deck leaves out keeps the listing default).
function takeRules(run) {
  const phase = run.kind === 'takeoff' ? 'takeoff' : 'landing';
  const rules = run[`${phase}_rules`] || {};
  const { prefix, defs } = PHASES[phase];
  for (const [key] of defs) setValue(`${prefix}-${key}`, rules[key]);
}

// A run's first case's conditions into the form.
function takeConditions(run) {
  const c = (run.cases || [])[0];
  if (!c) return;
  setValue('c-weight_lb', c.weight_lb);
  setValue('c-altitude_source', 'pressure'); // a deck gives the 1973 inputs: a pressure altitude and a headwind
  setValue('c-wind_kind', 'component');
  setValue('c-runway_altitude_ft', c.runway_altitude_ft);
  setValue('c-headwind_kt', c.headwind_kt);
  setValue('c-atmosphere', c.atmosphere.day);
  setValue('c-temperature_F', c.atmosphere.temperature_F);
  syncVisibility();
}

// One run: its aircraft and rules for its own phase only, and its first case's conditions.
function useDeckRun(run) {
  takeRules(run);
  takeConditions(run);
  const landing = $('landing-aircraft').value || $('aircraft').value; // the landing keeps the aircraft it had
  if (run.kind === 'takeoff') selectAircraft(run.aircraft_id, landing === run.aircraft_id ? '' : landing);
  else selectAircraft($('aircraft').value, run.aircraft_id);
}

// The deck's takeoff run for the takeoff and its landing run for the landing, each with its own aircraft and rules.
function useDeck(takeoff, landing) {
  takeRules(takeoff);
  takeRules(landing);
  takeConditions(takeoff);
  selectAircraft(takeoff.aircraft_id, landing.aircraft_id);
}
