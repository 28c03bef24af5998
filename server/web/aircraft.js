// The aircraft list, uploads of definitions and decks, and a deck's runs.
import { $ } from './dom.js';
import { fmt, kt, ft } from './format.js';
import { ApiProblem, api } from './http.js';
import { clearProblems, showProblem } from './problems.js';
import { syncVisibility } from './fields.js';
import { PHASES } from './phases.js';

export const SAMPLE_ID = 'milstol-1973-sample';

// ---------------------------------------------------------------- aircraft
const aircraftNames = new Map();

function addAircraftOption(id, label, select = false) {
  const sel = $('aircraft');
  let opt = [...sel.options].find((o) => o.value === id);
  if (!opt) {
    opt = new Option(label, id);
    sel.add(opt);
  } else if (label) {
    opt.textContent = label;
  }
  aircraftNames.set(id, label);
  if (select) sel.value = id;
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
    addAircraftOption(SAMPLE_ID, SAMPLE_ID, true);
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
    addAircraftOption(r.id, `${name} (uploaded)`, true);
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

function renderDeck(fileName, deck) {
  const section = $('deck-results');
  section.replaceChildren();
  const head = document.createElement('header');
  const h = document.createElement('h2');
  h.textContent = `Deck ${fileName}`;
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'link';
  close.textContent = 'Close';
  close.onclick = () => (section.hidden = true);
  head.append(h, close);
  const sub = document.createElement('p');
  sub.className = 'note';
  sub.textContent = [deck.engine_id, ...(deck.titles || [])].map((s) => (s || '').trim()).filter(Boolean).join(' — ');
  section.append(head, sub);
  const title = (deck.titles && deck.titles[0] ? deck.titles[0].trim() : '') || fileName;
  (deck.runs || []).forEach((run, i) => {
    const label = `${title}: ${run.kind} run, line ${run.line}`;
    addAircraftOption(run.aircraft_id, `Deck ${label}`);
    const block = document.createElement('div');
    block.className = 'deck-run';
    block.dataset.testid = 'deck-run';
    const bar = document.createElement('div');
    bar.className = 'deck-run-head';
    const t = document.createElement('strong');
    t.textContent = `Run ${i + 1}: ${run.kind}, deck line ${run.line}`;
    const id = document.createElement('code');
    id.textContent = run.aircraft_id;
    const use = document.createElement('button');
    use.type = 'button';
    use.textContent = 'Use this aircraft';
    use.dataset.testid = 'use-deck-aircraft';
    use.onclick = () => useDeckRun(run, label);
    bar.append(t, id, use);
    block.append(bar);
    const table = document.createElement('table');
    table.className = 'grid-table';
    const takeoff = run.kind === 'takeoff';
    const cols = takeoff
      ? ['Weight (lb)', 'Altitude (ft)', 'Atmosphere', 'Status', 'V1 (kt)', 'VR (kt)', 'VLOF (kt)', 'Balanced field (ft)']
      : ['Weight (lb)', 'Altitude (ft)', 'Atmosphere', 'Status', 'Approach (kt)', 'Stall (kt)', 'Air (ft)', 'Total (ft)'];
    table.innerHTML = `<thead><tr>${cols.map((c) => `<th>${c}</th>`).join('')}</tr></thead>`;
    const body = document.createElement('tbody');
    for (const c of run.cases || []) {
      const r = takeoff ? c.takeoff : c.landing;
      const cells = takeoff
        ? [fmt(c.weight_lb, 0), fmt(c.runway_altitude_ft, 0), atmText(c.atmosphere), r.status, kt(r.v1_kt), kt(r.vr_kt), kt(r.vlof_kt), ft(r.balanced_field_length_ft)]
        : [fmt(c.weight_lb, 0), fmt(c.runway_altitude_ft, 0), atmText(c.atmosphere), r.status, kt(r.approach_speed_kt), kt(r.stall_speed_kt), ft(r.air_distance_ft), ft(r.total_distance_ft)];
      const tr = document.createElement('tr');
      for (const v of cells) {
        const td = document.createElement('td');
        td.textContent = v;
        tr.append(td);
      }
      body.append(tr);
    }
    table.append(body);
    block.append(table);
    section.append(block);
  });
  section.hidden = false;
}

function atmText(a) {
  if (!a) return '';
  return a.day === 'temperature' ? `${a.temperature_F} °F` : a.day;
}

// Takes a deck run's aircraft, its ground rules and its first case's conditions.
function useDeckRun(run, label) {
  addAircraftOption(run.aircraft_id, `Deck ${label}`, true);
  const rules = run.takeoff_rules || run.landing_rules || {};
  const { prefix, defs } = PHASES[run.takeoff_rules ? 'takeoff' : 'landing'];
  for (const [key] of defs) if (key in rules) $(`${prefix}-${key}`).value = rules[key];
  const c = (run.cases || [])[0];
  if (c) {
    $('c-weight_lb').value = c.weight_lb;
    $('c-runway_altitude_ft').value = c.runway_altitude_ft;
    $('c-headwind_kt').value = c.headwind_kt;
    $('c-atmosphere').value = c.atmosphere.day;
    $('c-temperature_F').value = c.atmosphere.temperature_F ?? '';
    syncVisibility();
  }
  $('aircraft-note').textContent = `Using the deck's ${run.kind} aircraft ${run.aircraft_id} with its ${run.kind} rules.`;
}
