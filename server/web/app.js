// MILSTOL mission planner: inputs, calls to the /v1 API, results and charts.
import { lineChart } from './chart.js';

const SAMPLE_ID = 'milstol-1973-sample';
const $ = (id) => document.getElementById(id);

// ---------------------------------------------------------------- fields
// [key, label, listing name, unit, default (placeholder), prefilled value, hint]
const CONDITIONS = [
  ['weight_lb', 'Gross weight', 'WT', 'lb', 'required', null],
  ['runway_altitude_ft', 'Runway altitude', 'HF', 'ft', 0, null],
  ['atmosphere', 'Atmosphere', 'IATM', '', null, 'standard'],
  ['temperature_F', 'Temperature', 'TEMF', '°F', 'required', null],
  ['headwind_kt', 'Headwind', 'VWK', 'kt', 0, null, 'equivalent airspeed; negative for a tailwind'],
];
const TAKEOFF = [
  ['vmcg_kt', 'VMCG, min. control ground', 'VMCGK', 'kt', 'required', 65],
  ['vmca_kt', 'VMCA, min. control air', 'VMCAK', 'kt', 0, 85],
  ['flap_deg', 'Flap deflection', 'DFLP', 'deg', 25, 25],
  ['liftoff_speed_ratio', 'Liftoff speed / VMCA', 'VSC', '', 1.05, null],
  ['liftoff_load_factor_increment', 'Liftoff load factor incr.', 'DGLO', 'g', 0.1, null],
  ['rotation_rate_dps', 'Rotation rate', 'ROTATN', 'deg/s', 8, null],
  ['rolling_friction', 'Rolling friction', 'RCOEF', '', 0.1, null],
  ['braking_friction', 'Braking friction', 'BCOEF', '', 0.3, null],
  ['reaction_time_s', 'Reaction time', 'TIMR', 's', 1, null],
  ['braking_delay_s', 'Braking delay after reaction', 'TIMB', 's', 2, null],
];
const LANDING = [
  ['flap_deg', 'Flap deflection', 'DFLP', 'deg', 60, 50],
  ['max_sink_rate_fps', 'Max. sink rate', 'RS', 'ft/s', 10, 12],
  ['obstacle_height_ft', 'Obstacle height', 'HFOB', 'ft', 50, null],
  ['glide_slope_deg', 'Glide slope', 'GAMMA', 'deg', -7.5, null],
  ['approach_speed_ratio', 'Approach speed ratio', 'APR', '', 1.1, null],
  ['obstacle_load_factor_increment', 'Obstacle load factor incr.', 'DGTH', 'g', 0.3, null],
  ['touchdown_load_factor_increment', 'Touchdown load factor incr.', 'DGTD', 'g', 0.15, null],
  ['rotation_rate_dps', 'Nosedown rate', 'ROTATN', 'deg/s', 8, null],
  ['brake_delay_s', 'Brake delay', 'TBRK', 's', 2, null],
  ['dumper_delay_s', 'Lift dumper delay', 'TSP', 's', 2, null],
  ['reverse_delay_s', 'Reverse thrust delay', 'TREV', 's', 2, null],
  ['rolling_friction', 'Rolling friction', 'RCOEF', '', 0.1, null],
  ['braking_friction', 'Braking friction', 'BCOEF', '', 0.3, null],
  ['vmcg_kt', 'VMCG', 'VMCGK', 'kt', 0, null],
  ['vmca_kt', 'VMCA', 'VMCAK', 'kt', 0, null],
];
const ACCURACY = [
  ['mode', 'Integration', '', '', null, 'faithful'],
  ['tolerance', 'Tolerance', '', '', 1e-8, null, 'relative local error per step, 1e-12 to 1e-3'],
];
// The weight-limit search: the phase's distance available (empty: that phase is skipped) and the range searched.
const LIMITS = [
  ['runway_length_available_ft', 'Runway length available', '', 'ft', 'skip', 3200],
  ['landing_distance_available_ft', 'Landing distance available', '', 'ft', 'skip', 1400],
  ['min_weight_lb', 'Lightest weight searched', '', 'lb', 'required', 100000],
  ['max_weight_lb', 'Heaviest weight searched', '', 'lb', 'required', 160000],
  ['min_climb_rate_fpm', 'Min. engine-out climb rate', '', 'ft/min', 'none', null, 'at liftoff; takeoff only'],
];
const SWEEP = [
  ['weight_from', 'Weights from', '', 'lb', 'required', 110000],
  ['weight_to', 'to', '', 'lb', 'required', 150000],
  ['weight_step', 'in steps of', '', 'lb', 'required', 5000],
  ['altitudes', 'Runway altitudes', '', 'ft', 'e.g. 0, 2500, 5000', '0, 2500, 5000'],
  ['atmospheres', 'Atmospheres', '', '', 'as above', '', 'days or temperatures in °F, e.g. hot, standard, 95'],
];
const ATMOSPHERES = [
  ['standard', 'Standard day (1962 US)'],
  ['tropic', 'MIL-STD-210A tropic day'],
  ['polar', 'MIL-STD-210A polar day'],
  ['hot', 'MIL-STD-210A hot day'],
  ['cold', 'MIL-STD-210A cold day'],
  ['temperature', 'Temperature (°F)'],
];
const ACCURACY_MODES = [
  ['faithful', 'Faithful: the 1973 program'],
  ['converged', 'Converged: error-controlled'],
];
const CHOICES = { atmosphere: ATMOSPHERES, mode: ACCURACY_MODES };
const TEXT_FIELDS = new Set(['altitudes', 'atmospheres']);

// What differs between the takeoff and the landing of each request and analysis.
const PHASES = {
  takeoff: {
    prefix: 't', defs: TAKEOFF, rulesKey: 'takeoff_rules', chartId: 'takeoff-chart',
    render: renderTakeoff, renderChart: renderTakeoffChart, clear: clearTakeoff,
    available: 'runway_length_available_ft', distance: 'balanced_field_length_ft', next: 'next_balanced_field_length_ft',
    distanceName: 'balanced field length', availableName: 'runway length available', title: 'Takeoff',
    jumpCause: 'a 1% raise of the liftoff speed, or one more balancing iteration',
  },
  landing: {
    prefix: 'l', defs: LANDING, rulesKey: 'landing_rules', chartId: 'landing-chart',
    render: renderLanding, renderChart: renderLandingChart, clear: clearLanding,
    available: 'landing_distance_available_ft', distance: 'total_distance_ft', next: 'next_total_distance_ft',
    distanceName: 'total landing distance', availableName: 'landing distance available', title: 'Landing',
    jumpCause: 'a discrete change of the approach or touchdown',
  },
};
const PHASE_LIST = ['takeoff', 'landing'];

function buildFields(containerId, prefix, defs) {
  const box = $(containerId);
  for (const [key, label, code, unit, def, value, hint] of defs) {
    const id = `${prefix}-${key}`;
    const row = document.createElement('div');
    row.className = 'field';
    row.id = `${id}-row`;
    const lab = document.createElement('label');
    lab.htmlFor = id;
    lab.textContent = label;
    if (code) {
      const c = document.createElement('code');
      c.textContent = code;
      c.title = 'name in the 1973 listing';
      lab.append(' ', c);
    }
    if (unit) {
      const hidden = document.createElement('span');
      hidden.className = 'sr-only';
      hidden.textContent = ` (${unit})`;
      lab.append(hidden);
    }
    let input;
    if (CHOICES[key]) {
      input = document.createElement('select');
      for (const [v, text] of CHOICES[key]) input.add(new Option(text, v));
      row.classList.add('wide');
    } else {
      input = document.createElement('input');
      input.type = TEXT_FIELDS.has(key) ? 'text' : 'number';
      if (TEXT_FIELDS.has(key)) row.classList.add('text');
      if (input.type === 'number') input.step = 'any';
      input.inputMode = 'decimal';
      input.placeholder = typeof def === 'number' ? String(def) : def;
      if (typeof def === 'number') input.title = `Listing default: ${def}${unit ? ' ' + unit : ''}`;
    }
    input.id = id;
    input.name = id;
    input.dataset.testid = id;
    input.dataset.default = value ?? '';
    if (value !== null && value !== undefined) input.value = value;
    const u = document.createElement('span');
    u.className = 'unit';
    u.textContent = unit;
    const msg = document.createElement('div');
    msg.className = 'field-error';
    msg.id = `${id}-error`;
    row.append(lab, input, u, msg);
    if (hint) {
      const h = document.createElement('div');
      h.className = 'hint';
      h.id = `${id}-hint`;
      h.textContent = hint;
      row.append(h);
      input.setAttribute('aria-describedby', h.id);
    }
    box.append(row);
  }
}

// ---------------------------------------------------------------- numbers
function fmt(v, decimals) {
  if (typeof v !== 'number' || !Number.isFinite(v)) return '—';
  return v.toLocaleString('en-US', { minimumFractionDigits: decimals, maximumFractionDigits: decimals });
}
const kt = (v) => fmt(v, 2);
const ft = (v) => fmt(v, 1);
const sec = (v) => fmt(v, 2);
const deg = (v) => fmt(v, 3);
function setText(id, text) {
  const e = $(id);
  if (e) e.textContent = text;
}

// ---------------------------------------------------------------- input reading
class InputError extends Error {
  constructor(inputId, message) {
    super(message);
    this.inputId = inputId;
  }
}

function numberOf(id, { required = false } = {}) {
  const input = $(id);
  if (input.validity && input.validity.badInput) throw new InputError(id, 'is not a number');
  const text = input.value.trim();
  if (text === '') {
    if (required) throw new InputError(id, 'is required');
    return undefined;
  }
  return Number(text);
}

function readObject(prefix, defs) {
  const out = {};
  for (const [key] of defs) {
    const v = numberOf(`${prefix}-${key}`);
    if (v !== undefined) out[key] = v;
  }
  return out;
}

function readAtmosphere() {
  const day = $('c-atmosphere').value;
  if (day !== 'temperature') return { day };
  const t = numberOf('c-temperature_F');
  return t === undefined ? { day } : { day, temperature_F: t };
}

function readConditions() {
  const c = {};
  const w = numberOf('c-weight_lb');
  if (w !== undefined) c.weight_lb = w;
  const h = numberOf('c-runway_altitude_ft');
  if (h !== undefined) c.runway_altitude_ft = h;
  const v = numberOf('c-headwind_kt');
  if (v !== undefined) c.headwind_kt = v;
  c.atmosphere = readAtmosphere();
  return c;
}

function readAccuracy() {
  const mode = $('a-mode').value;
  if (mode !== 'converged') return { mode };
  const tolerance = numberOf('a-tolerance');
  return tolerance === undefined ? { mode } : { mode, tolerance };
}

// The weight-limit query's own fields; a phase without its distance available is not asked.
function readLimits() {
  const out = readObject('w', LIMITS);
  const asked = PHASE_LIST.filter((p) => out[PHASES[p].available] !== undefined);
  if (asked.length)
    for (const key of ['min_weight_lb', 'max_weight_lb']) if (out[key] === undefined) throw new InputError(`w-${key}`, 'is required for a weight limit');
  return { ...out, asked };
}

const DAYS = new Set(ATMOSPHERES.map(([day]) => day).filter((d) => d !== 'temperature'));

// "hot, standard, 95 °F" -> atmospheres; empty -> the conditions' own.
function readAtmospheres(own) {
  const text = $('s-atmospheres').value.trim();
  if (!text) return [own];
  const list = text.split(/[,;]+/).map((t) => t.trim()).filter(Boolean).map((t) => {
    const day = t.toLowerCase().replace(/\s+day$/, '');
    if (DAYS.has(day)) return { day };
    const f = Number(t.replace(/\s*°?\s*F$/i, ''));
    if (t !== '' && Number.isFinite(f)) return { day: 'temperature', temperature_F: f };
    throw new InputError('s-atmospheres', `"${t}" is neither a day (${[...DAYS].join(', ')}) nor a temperature in °F`);
  });
  if (list.length > 6) throw new InputError('s-atmospheres', 'at most 6 atmospheres');
  return list;
}

function readSweep() {
  const from = numberOf('s-weight_from', { required: true });
  const to = numberOf('s-weight_to', { required: true });
  const step = numberOf('s-weight_step', { required: true });
  if (!(step > 0)) throw new InputError('s-weight_step', 'must be > 0');
  if (to < from) throw new InputError('s-weight_to', 'must not be below the first weight');
  const weights = [];
  for (let w = from; w <= to + step * 1e-9; w += step) weights.push(Math.round(w * 1000) / 1000);
  if (weights.length > 200) throw new InputError('s-weight_step', `gives ${weights.length} weights; at most 200`);
  const text = $('s-altitudes').value.trim();
  if (!text) throw new InputError('s-altitudes', 'is required');
  const altitudes = text.split(/[\s,;]+/).filter(Boolean).map(Number);
  if (altitudes.some((a) => !Number.isFinite(a))) throw new InputError('s-altitudes', 'must be numbers separated by commas');
  if (altitudes.length > 8) throw new InputError('s-altitudes', 'at most 8 altitudes');
  return { weights, altitudes, atmospheres: readAtmospheres(readAtmosphere()) };
}

// ---------------------------------------------------------------- problems
// Where a problem's JSON pointer lands on the form, per request kind.
function inputForPointer(kind, pointer) {
  if (!pointer) return null;
  const parts = pointer.split('/').slice(1);
  const [a, b, c] = parts;
  if (a === 'aircraft_id' || a === 'aircraft') return kind === 'aircraft-upload' ? 'aircraft-file' : 'aircraft';
  if (kind === 'aircraft-upload') return 'aircraft-file';
  if (kind === 'deck') return 'deck-file';
  if (a === 'conditions') {
    if (b === 'atmosphere') return c === 'temperature_F' ? 'c-temperature_F' : 'c-atmosphere';
    return $(`c-${b}`) ? `c-${b}` : null;
  }
  if (a === 'rules') return kind.startsWith('takeoff') ? `t-${b}` : `l-${b}`;
  if (a === 'takeoff_rules') return `t-${b}`;
  if (a === 'landing_rules') return `l-${b}`;
  if (a === 'accuracy') return b === 'tolerance' ? 'a-tolerance' : 'a-mode';
  if (a === 'weights_lb') return 's-weight_from';
  if (a === 'runway_altitudes_ft') return 's-altitudes';
  if (a === 'headwinds_kt' || a === 'headwind_kt') return 'c-headwind_kt';
  if (a === 'atmospheres') {
    if ($('s-atmospheres').value.trim()) return 's-atmospheres';
    return c === 'temperature_F' ? 'c-temperature_F' : 'c-atmosphere';
  }
  return $(`w-${a}`) ? `w-${a}` : null;
}

const KIND_NAMES = {
  takeoff: 'Takeoff', landing: 'Landing', matrix: 'Weight sweep', charts: 'Charts', 'charts-csv': 'CSV download',
  'takeoff-weight-limit': 'Takeoff weight limit', 'landing-weight-limit': 'Landing weight limit',
  'takeoff-sensitivities': 'Takeoff sensitivities', 'landing-sensitivities': 'Landing sensitivities',
  'aircraft-upload': 'Aircraft upload', deck: 'Deck', aircraft: 'Aircraft list', input: 'Input',
};

// An input's label as the form shows it, with its unit: "Runway length available (ft)".
function fieldName(inputId) {
  const label = document.querySelector(`label[for="${inputId}"]`);
  if (!label) return inputId;
  const unit = label.querySelector('.sr-only')?.textContent || '';
  return `${label.firstChild?.textContent?.trim() || inputId}${unit}`;
}

function clearProblems() {
  $('problems').replaceChildren();
  for (const e of document.querySelectorAll('.invalid')) {
    e.classList.remove('invalid');
    e.removeAttribute('aria-invalid');
  }
  for (const e of document.querySelectorAll('.field-error')) e.textContent = '';
}

function openSection(input) {
  const details = input.closest('details');
  if (details) details.open = true;
}

// Shows a problem+json body (or a local complaint) verbatim, and marks the input it names.
function showProblem(kind, problem) {
  const signature = JSON.stringify([problem.status, problem.title, problem.detail, problem.pointer, problem.line]);
  const same = [...$('problems').children].find((b) => b.dataset.signature === signature);
  if (same) {
    // The same complaint about the same input from another request: say so once.
    same.dataset.kinds += ` ${kind}`;
    const names = same.dataset.kinds.split(' ').map((k, i) => (i ? (KIND_NAMES[k] || k).toLowerCase() : KIND_NAMES[k] || k));
    same.querySelector('.problem-head').textContent = `${names.join(' and ')}: ${problem.status ? problem.status + ' ' : ''}${problem.title || 'request failed'}`;
    return;
  }
  const box = document.createElement('div');
  box.dataset.signature = signature;
  box.dataset.kinds = kind;
  box.className = 'problem';
  box.setAttribute('role', 'alert');
  box.dataset.testid = 'problem';
  box.dataset.kind = kind;
  const head = document.createElement('div');
  head.className = 'problem-head';
  const status = problem.status ? `${problem.status} ` : '';
  head.textContent = `${KIND_NAMES[kind] || kind}: ${status}${problem.title || 'request failed'}`;
  const detail = document.createElement('code');
  detail.className = 'problem-detail';
  detail.dataset.testid = 'problem-detail';
  detail.textContent = problem.detail || '';
  box.append(head, detail);
  const inputId = problem.inputId || inputForPointer(kind, problem.pointer);
  const input = inputId && $(inputId);
  const extra = [];
  if (input) extra.push(`field: ${fieldName(inputId)}`);
  if (problem.pointer) extra.push(`pointer ${problem.pointer}`);
  if (problem.line) extra.push(`deck line ${problem.line}`);
  if (problem.type) extra.push(problem.type);
  if (extra.length) {
    const meta = document.createElement('div');
    meta.className = 'problem-meta';
    meta.textContent = extra.join(' · ');
    box.append(meta);
  }
  $('problems').append(box);
  if (input) {
    input.classList.add('invalid');
    input.setAttribute('aria-invalid', 'true');
    input.dataset.problemPointer = problem.pointer || '';
    const msg = $(`${inputId}-error`) || input.closest('.field, .upload')?.querySelector('.field-error');
    if (msg) msg.textContent = problem.detail || problem.title || '';
    openSection(input);
    if (document.querySelectorAll('.invalid').length === 1) input.scrollIntoView({ block: 'nearest' });
  }
}

// ---------------------------------------------------------------- HTTP
class ApiProblem extends Error {
  constructor(problem) {
    super(problem.detail || problem.title);
    this.problem = problem;
  }
}

function parseJson(text) {
  try {
    return text ? JSON.parse(text) : null;
  } catch {
    return null; // not JSON
  }
}

// One request; a failed answer throws its problem+json as an ApiProblem. Returns the body text and its type.
async function send(method, path, body, { contentType = 'application/json', accept, signal } = {}) {
  let res;
  try {
    const headers = body === undefined ? {} : { 'Content-Type': contentType };
    if (accept) headers.Accept = accept;
    res = await fetch(path, {
      method,
      headers,
      body: body === undefined ? undefined : typeof body === 'string' ? body : JSON.stringify(body),
      signal,
    });
  } catch (e) {
    if (e.name === 'AbortError') throw e;
    throw new ApiProblem({ title: 'The server could not be reached', detail: String(e.message || e) });
  }
  const text = await res.text();
  if (!res.ok) {
    const json = parseJson(text);
    throw new ApiProblem(json && typeof json === 'object' ? json : { status: res.status, title: res.statusText, detail: text });
  }
  return { text, type: res.headers.get('Content-Type') || '' };
}

async function api(method, path, body, contentType = 'application/json', signal) {
  return parseJson((await send(method, path, body, { contentType, signal })).text);
}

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

async function loadAircraftList() {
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

async function uploadAircraft(file) {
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

async function uploadDeck(file) {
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

// ---------------------------------------------------------------- results
const STATUS_OK = new Set(['balanced', 'balanced_at_vmcg', 'ok']);

function setStatus(id, status) {
  const e = $(id);
  e.textContent = status.replaceAll('_', ' ');
  e.dataset.status = status;
  e.className = `status ${STATUS_OK.has(status) ? 'good' : 'bad'}`;
}

function renderWarnings(id, warnings) {
  const box = $(id);
  box.replaceChildren();
  const loud = warnings.filter((w) => w.severity !== 'info');
  const info = warnings.filter((w) => w.severity === 'info');
  const item = (w) => {
    const li = document.createElement('li');
    li.className = `msg ${w.severity}`;
    li.dataset.code = w.code;
    const sev = document.createElement('span');
    sev.className = 'sev';
    sev.textContent = w.severity;
    const code = document.createElement('code');
    code.textContent = w.code;
    const m = document.createElement('span');
    m.textContent = w.message;
    li.append(sev, code, m);
    return li;
  };
  if (loud.length) {
    const ul = document.createElement('ul');
    ul.className = 'loud';
    loud.forEach((w) => ul.append(item(w)));
    box.append(ul);
  }
  if (info.length) {
    const d = document.createElement('details');
    const s = document.createElement('summary');
    s.textContent = `Program messages (${info.length})`;
    const ul = document.createElement('ul');
    info.forEach((w) => ul.append(item(w)));
    d.append(s, ul);
    box.append(d);
  }
}

function clearTakeoff() {
  for (const id of ['v1-kt', 'vr-kt', 'vlof-kt', 'vstall-kt', 'balanced-field-ft', 'balance-iterations', 'continued-distance-ft',
    'continued-time-s', 'aborted-distance-ft', 'aborted-time-s', 'seg-v1-ft', 'seg-v1-s', 'seg-vr-ft', 'seg-vr-s', 'seg-rot-ft',
    'seg-rot-s', 'seg-stop-ft', 'seg-stop-s']) setText(id, '—');
  setText('takeoff-facts', '');
  $('takeoff-warnings').replaceChildren();
}

function clearLanding() {
  for (const id of ['approach-speed-kt', 'landing-stall-kt', 'glide-slope-deg', 'landing-total-ft', 'landing-total-s', 'landing-air-ft',
    'landing-air-s', 'landing-ground-ft', 'landing-ground-s', 'nosedown-ft', 'nosedown-s', 'braking-ft', 'braking-s']) setText(id, '—');
  setText('landing-facts', '');
  $('landing-warnings').replaceChildren();
}

// A run that ended without an answer reports zeros: show those as dashes.
function figures(status) {
  if (STATUS_OK.has(status)) return { kt, ft, sec, deg };
  const dash = (f) => (v) => (v === 0 ? '—' : f(v));
  return { kt: dash(kt), ft: dash(ft), sec: dash(sec), deg: dash(deg) };
}

function renderTakeoff(resp) {
  const r = resp.result;
  const { kt, ft, sec, deg } = figures(r.status);
  setStatus('takeoff-status', r.status);
  setText('v1-kt', kt(r.v1_kt));
  setText('vr-kt', kt(r.vr_kt));
  setText('vlof-kt', kt(r.vlof_kt));
  setText('vstall-kt', kt(r.vstall_kt));
  setText('balanced-field-ft', ft(r.balanced_field_length_ft));
  setText('balance-iterations', String(r.balance_iterations));
  setText('continued-distance-ft', ft(r.continued_distance_ft));
  setText('continued-time-s', sec(r.continued_time_s));
  setText('aborted-distance-ft', ft(r.aborted_distance_ft));
  setText('aborted-time-s', sec(r.aborted_time_s));
  const s = r.segments;
  setText('seg-v1-ft', ft(s.ground_run_to_v1_ft));
  setText('seg-v1-s', sec(s.ground_run_to_v1_s));
  setText('seg-vr-ft', ft(s.v1_to_vr_ft));
  setText('seg-vr-s', sec(s.v1_to_vr_s));
  setText('seg-rot-ft', ft(s.rotation_ft));
  setText('seg-rot-s', sec(s.rotation_s));
  setText('seg-stop-ft', ft(s.stop_from_v1_ft));
  setText('seg-stop-s', sec(s.stop_from_v1_s));
  const lo = r.liftoff || {};
  if (!r.vlof_kt) setText('takeoff-facts', '');
  else setText('takeoff-facts',
    `Liftoff at ${fmt(lo.speed_factor, 2)} × ${lo.speed_reference === 'vstall' ? 'Vstall' : 'VMCA'}, alpha ${deg(lo.alpha_deg)} deg, ` +
    `CL ${fmt(lo.cl, 3)}; engine-out climb rate available ${fmt(lo.climb_rate_available_fpm, 0)} ft/min. ` +
    `VMCG ${kt(r.vmcg_kt)} kt, VMCA ${kt(r.vmca_kt)} kt.`);
  renderWarnings('takeoff-warnings', r.warnings || []);
}

function renderLanding(resp) {
  const r = resp.result;
  const { kt, ft, sec, deg } = figures(r.status);
  setStatus('landing-status', r.status);
  setText('approach-speed-kt', kt(r.approach_speed_kt));
  setText('landing-stall-kt', kt(r.stall_speed_kt));
  setText('glide-slope-deg', deg(r.glide_slope_deg));
  setText('landing-total-ft', ft(r.total_distance_ft));
  setText('landing-total-s', sec(r.total_time_s));
  setText('landing-air-ft', ft(r.air_distance_ft));
  setText('landing-air-s', sec(r.air_time_s));
  setText('landing-ground-ft', ft(r.ground_distance_ft));
  setText('landing-ground-s', sec(r.ground_time_s));
  const s = r.segments;
  setText('nosedown-ft', ft(s.nosedown_distance_ft));
  setText('nosedown-s', sec(s.nosedown_time_s));
  setText('braking-ft', ft(s.braking_distance_ft));
  setText('braking-s', sec(s.braking_time_s));
  setText('obstacle-note', `over a ${fmt(resp.rules?.obstacle_height_ft ?? 50, 0)} ft obstacle`);
  const td = r.touchdown || {};
  if (!r.approach_speed_kt) setText('landing-facts', '');
  else setText('landing-facts',
    `Approach at ${fmt(r.approach_speed_factor, 3)} × Vstall. Touchdown alpha ${deg(td.alpha_deg)} deg, attitude ${deg(td.theta_deg)} deg, ` +
    `sink rate ${fmt(td.sink_rate_fpm, 0)} ft/min, throttle ${fmt(td.throttle, 3)}; engine-out climb rate available ` +
    `${fmt(td.climb_rate_available_fpm, 0)} ft/min at touchdown.`);
  renderWarnings('landing-warnings', r.warnings || []);
}

// ---------------------------------------------------------------- analyses
const lb = (v) => fmt(v, 0);
const cap = (s) => s.charAt(0).toUpperCase() + s.slice(1);
const words = (s) => String(s || '').replaceAll('_', ' ');

function accuracyText(a) {
  return a && a.mode === 'converged' ? `converged, tolerance ${a.tolerance}` : 'faithful 1973';
}

// The accuracy mode that answered, as the response echoes it.
function showAccuracy(id, accuracy) {
  const e = $(id);
  e.textContent = accuracy ? accuracyText(accuracy) : '';
  e.dataset.mode = accuracy ? accuracy.mode : '';
  e.title = !accuracy ? '' : accuracy.mode === 'converged'
    ? 'Adaptive error-controlled integration, exact events, balance closed to 0.01 ft'
    : 'The 1973 program: its fixed-step integration and balancing';
}

function clearLimit(phase, message = '') {
  const box = $(`${phase}-limit`);
  box.dataset.status = '';
  $(`${phase}-limit-lb`).dataset.value = '';
  setText(`${phase}-limit-lb`, '—');
  setText(`${phase}-limit-sub`, '');
  setText(`${phase}-limit-binding`, '');
  $(`${phase}-limit-binding`).dataset.binding = '';
  setText(`${phase}-limit-msg`, message);
  $(`${phase}-limit-msg`).className = 'limit-msg';
}

// The binding constraint in plain words. `resp` echoes the query (range, distance, climb rate).
function bindingText(phase, resp) {
  const P = PHASES[phase];
  const w = resp.weight_limit;
  const none = w.status === 'none_fits';
  const lead = none ? 'Nothing fits because of' : 'Limited by';
  const heavier = none ? `even at ${lb(w.next_weight_lb ?? resp.min_weight_lb)} lb` : 'any heavier and';
  const avail = `${lb(resp[P.available])} ft available`;
  switch (w.binding_constraint) {
    case 'field_length':
      return `${lead} the ${phase === 'takeoff' ? 'runway length' : 'landing distance'}: ${heavier} the ${P.distanceName} ` +
        `${none ? 'exceeds' : 'would exceed'} the ${avail}.`;
    case 'climb_rate':
      return `${lead} the climb rate: ${heavier} the engine-out climb rate at liftoff ${none ? 'is' : 'would be'} below ` +
        `the ${lb(resp.min_climb_rate_fpm)} ft/min minimum.`;
    case 'max_weight':
      return `Limited by the top of the range searched: every weight up to ${lb(resp.max_weight_lb)} lb fits.`;
    case 'solver_status':
      return `${lead} the program: ${heavier} the ${phase} has no valid solution ` +
        `(it ends "${words(w.binding_status)}").`;
    default:
      return `${lead} ${words(w.binding_constraint)}.`;
  }
}

function limitMessage(phase, resp) {
  const P = PHASES[phase];
  const w = resp.weight_limit;
  const d = w[P.distance], next = w[P.next];
  switch (w.status) {
    case 'none_fits':
      return `No weight from ${lb(resp.min_weight_lb)} to ${lb(resp.max_weight_lb)} lb fits` +
        (w.binding_constraint === 'field_length' && next != null ? `: at ${lb(w.next_weight_lb)} lb the ${P.distanceName} is ${ft(next)} ft.` : '.');
    case 'max_weight_fits':
      return `Every weight in the range fits: at ${lb(w.weight_lb)} lb the ${P.distanceName} is ${ft(d)} ft, ` +
        `${ft(w.margin_ft)} ft inside the ${P.availableName}. Raise the heaviest weight searched to find the limit.`;
    case 'deadline_exceeded':
      return `The server's compute deadline ended the search: ${w.weight_lb != null ? `${lb(w.weight_lb)} lb is the heaviest weight known to fit so far` : 'no weight is known to fit'}.`;
    default:
      if (w.distance_jumps)
        return `No weight puts the field within a foot: the ${P.distanceName} jumps from ${ft(d)} to ${ft(next)} ft ` +
          `at ${lb(w.next_weight_lb)} lb (${P.jumpCause}).`;
      return '';
  }
}

function renderLimit(phase, resp) {
  const P = PHASES[phase];
  const w = resp.weight_limit;
  $(`${phase}-limit`).dataset.status = w.status;
  const value = $(`${phase}-limit-lb`);
  value.textContent = w.weight_lb == null ? '—' : lb(w.weight_lb);
  value.dataset.value = w.weight_lb ?? '';
  const d = w[P.distance];
  setText(`${phase}-limit-sub`, d == null ? ''
    : `${cap(P.distanceName)} ${ft(d)} ft of the ${lb(w[P.available])} ft available: margin ${ft(w.margin_ft)} ft; ${w.solver_runs} solver runs`);
  setText(`${phase}-limit-binding`, bindingText(phase, resp));
  $(`${phase}-limit-binding`).dataset.binding = w.binding_constraint;
  const message = limitMessage(phase, resp);
  setText(`${phase}-limit-msg`, message);
  $(`${phase}-limit-msg`).className = `limit-msg${message ? ' warn' : ''}`;
  showAccuracy('limit-accuracy', resp.accuracy);
}

// [key, row label, value field, unit, step field, step unit, step decimals]
const SENSITIVITIES = [
  ['weight', 'Weight', 'ft_per_1000_lb', 'ft per 1,000 lb', 'step_lb', 'lb', 0],
  ['runway_altitude', 'Runway altitude', 'ft_per_1000_ft', 'ft per 1,000 ft', 'step_ft', 'ft', 0],
  ['temperature', 'Temperature', 'ft_per_deg_F', 'ft per °F', 'step_deg_F', '°F', 1],
  ['headwind', 'Headwind', 'ft_per_kt', 'ft per kt', 'step_kt', 'kt', 1],
];

function buildSensitivityRows() {
  const body = $('sens-rows');
  for (const [key, label, , unit] of SENSITIVITIES) {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.append(label, ' ');
    const u = document.createElement('small');
    u.textContent = `(${unit})`;
    th.append(u);
    tr.append(th);
    for (const phase of PHASE_LIST) {
      const td = document.createElement('td');
      td.id = `sens-${phase}-${key}-cell`;
      const b = document.createElement('b');
      b.id = `sens-${phase}-${key}`;
      b.dataset.testid = b.id;
      b.textContent = '—';
      const how = document.createElement('div');
      how.className = 'how';
      how.id = `sens-${phase}-${key}-how`;
      const flag = document.createElement('div');
      flag.className = 'flag';
      flag.id = `sens-${phase}-${key}-flag`;
      flag.dataset.testid = 'sens-flag';
      td.append(b, how, flag);
      tr.append(td);
    }
    body.append(tr);
  }
}

const signed = (v, decimals) => (v > 0 ? '+' : '') + fmt(v, decimals);

function clearSensitivities(phase) {
  setText(`sens-${phase}-base`, '');
  for (const [key] of SENSITIVITIES) {
    setText(`sens-${phase}-${key}`, '—');
    setText(`sens-${phase}-${key}-how`, '');
    setText(`sens-${phase}-${key}-flag`, '');
    const cell = $(`sens-${phase}-${key}-cell`);
    cell.dataset.valid = '';
    cell.dataset.spansJump = '';
  }
}

function renderSensitivities(phase, resp) {
  const P = PHASES[phase];
  const base = resp.base;
  setText(`sens-${phase}-base`, `${P.title} at ${lb(resp.conditions?.weight_lb)} lb: ${P.distanceName} ` +
    `${base.valid ? `${ft(base[P.distance])} ft` : 'none'} (${words(base.status)}), ${resp.solver_runs} solver runs.`);
  for (const [key, , valueKey, , stepKey, stepUnit, decimals] of SENSITIVITIES) {
    const s = resp.sensitivities[key];
    const cell = $(`sens-${phase}-${key}-cell`);
    cell.dataset.valid = String(s.valid);
    cell.dataset.spansJump = String(s.spans_jump);
    setText(`sens-${phase}-${key}`, s[valueKey] == null ? '—' : signed(s[valueKey], 2));
    const step = s[stepKey];
    const sign = s.scheme === 'central' ? '±' : step < 0 ? '−' : '+';
    setText(`sens-${phase}-${key}-how`, `${s.scheme} difference, ${sign}${fmt(Math.abs(step), decimals)} ${stepUnit}`);
    const flag = $(`sens-${phase}-${key}-flag`);
    flag.replaceChildren();
    const what = !s.valid ? 'not valid' : s.spans_jump ? 'spans a jump' : '';
    if (what) {
      const badge = document.createElement('strong');
      badge.textContent = what;
      flag.append(badge, s.note ? `: ${s.note}` : '');
    }
  }
  showAccuracy('sens-accuracy', resp.accuracy);
}

// ---------------------------------------------------------------- time histories
// Rows of one segment of the final iteration, as objects.
function historyRows(history) {
  const col = Object.fromEntries(history.columns.map((c, i) => [c, i]));
  const rows = history.rows.map((r) => ({
    segment: r[col.segment], iteration: r[col.iteration], step: r[col.integration_step], t: r[col.time_s],
    d: r[col.distance_ft], v: r[col.airspeed_kt], theta: r[col.theta_deg], alpha: r[col.alpha_deg], h: r[col.height_ft],
  }));
  const last = rows.reduce((m, r) => Math.max(m, r.iteration), 0);
  return (segment) => rows.filter((r) => r.segment === segment && r.iteration === last && r.step);
}

// One segment on the common timeline. The rows' time and distance count from
// the segment's origin (negative for a backward integration); `duration` and
// `length` are the summary's, which end the segment exactly where the program
// interpolated its event. `start` and `end` are the known boundary points in
// forward order; the rows between them are shifted to begin at (t0, d0).
function track(rows, { backward, duration, length, t0, d0, start, end }) {
  const inside = rows
    .map((r) => ({ ...r, u: backward ? duration + r.t : r.t, x: backward ? length + r.d : r.d }))
    .filter((r) => r.u > 1e-6 && r.u < duration - 1e-6)
    .sort((a, b) => a.u - b.u);
  const nearest = (which) => (inside.length ? inside[which === 'first' ? 0 : inside.length - 1] : {});
  const pts = [
    { t: t0, d: d0, v: start.v, theta: start.theta ?? nearest('first').theta ?? 0, alpha: start.alpha ?? nearest('first').alpha ?? 0 },
    ...inside.map((r) => ({ t: t0 + r.u, d: d0 + r.x, v: r.v, theta: r.theta, alpha: r.alpha })),
    { t: t0 + duration, d: d0 + length, v: end.v, theta: end.theta ?? nearest('last').theta ?? 0, alpha: end.alpha ?? nearest('last').alpha ?? 0 },
  ];
  return pts;
}

function takeoffTimeline(resp) {
  const r = resp.result;
  const s = r.segments;
  const seg = historyRows(r.history);
  const hw = Math.max(0, resp.conditions?.headwind_kt ?? 0);
  const t1 = s.ground_run_to_v1_s, d1 = s.ground_run_to_v1_ft;
  const t3 = s.v1_to_vr_s, d3 = s.v1_to_vr_ft;
  const run = track(seg(10), { backward: false, duration: t1, length: d1, t0: 0, d0: 0, start: { v: hw }, end: { v: r.v1_kt } });
  const continued = track(seg(6), { backward: true, duration: t3, length: d3, t0: t1, d0: d1, start: { v: r.v1_kt }, end: { v: r.vr_kt, theta: 0 } });
  const rotation = track(seg(4), {
    backward: true, duration: s.rotation_s, length: s.rotation_ft, t0: t1 + t3, d0: d1 + d3,
    start: { v: r.vr_kt, theta: 0 }, end: { v: r.vlof_kt, theta: r.liftoff?.alpha_deg, alpha: r.liftoff?.alpha_deg },
  });
  const aborted = track(seg(8), { backward: false, duration: s.stop_from_v1_s, length: s.stop_from_v1_ft, t0: t1, d0: d1, start: { v: r.v1_kt }, end: { v: hw } });
  return { run, engineOut: [...continued, ...rotation.slice(1)], aborted, t1, tr: t1 + t3, tlof: t1 + t3 + s.rotation_s, tstop: t1 + s.stop_from_v1_s };
}

function resetPlot(figId, text) {
  const plot = $(figId).querySelector('.plot');
  plot.classList.add('empty');
  plot.textContent = text;
}

const C = { run: '#1d5fb4', out: '#d4691c', abort: '#b3261e', ink: '#333', grey: '#6b7280' };

function renderTakeoffChart(resp) {
  const fig = $('takeoff-chart');
  const plot = fig.querySelector('.plot');
  const r = resp.result;
  if (!r.history || !(r.continued_time_s > 0 || r.aborted_time_s > 0))
    return resetPlot('takeoff-chart', `No time history: the takeoff ended with status ${r.status.replaceAll('_', ' ')}.`);
  const tl = takeoffTimeline(resp);
  const P = (pts, key) => pts.map((p) => [p.t, p[key]]);
  const svg = lineChart({
    title: 'Takeoff time history: speed, distance and attitude against time',
    width: 820,
    x: { label: 'Time from brake release (s)' },
    legend: [
      { label: 'All engines, 0 to V1', color: C.run },
      { label: 'Engine out, continued takeoff', color: C.out },
      { label: 'Aborted, V1 to stop', color: C.abort },
      { label: 'alpha (dashed)', color: C.grey, dash: '5 3' },
    ],
    events: [
      { x: tl.t1, label: `Engine failure V1 ${kt(r.v1_kt)} kt`, color: C.ink },
      { x: tl.tr, label: `Rotation VR ${kt(r.vr_kt)} kt`, color: C.out },
      { x: tl.tlof, label: `Liftoff VLOF ${kt(r.vlof_kt)} kt`, color: C.out },
      { x: tl.tstop, label: `Stop ${ft(r.aborted_distance_ft)} ft`, color: C.abort },
    ],
    panels: [
      {
        height: 170, y: { label: 'Airspeed (kt)', short: 'kt', zero: true },
        series: [
          { label: 'All engines', color: C.run, points: P(tl.run, 'v') },
          { label: 'Continued', color: C.out, points: P(tl.engineOut, 'v') },
          { label: 'Aborted', color: C.abort, points: P(tl.aborted, 'v') },
        ],
      },
      {
        height: 170, y: { label: 'Distance (ft)', short: 'ft', zero: true },
        series: [
          { label: 'All engines', color: C.run, points: P(tl.run, 'd') },
          { label: 'Continued', color: C.out, points: P(tl.engineOut, 'd') },
          { label: 'Aborted', color: C.abort, points: P(tl.aborted, 'd') },
        ],
      },
      {
        height: 120, y: { label: 'Attitude, alpha (deg)', short: 'deg', zero: true },
        series: [
          { label: 'Attitude', color: C.out, points: P(tl.engineOut, 'theta') },
          { label: 'Alpha', color: C.out, dash: '5 3', points: P(tl.engineOut, 'alpha') },
          { label: 'Alpha, all engines', color: C.run, dash: '5 3', points: P(tl.run, 'alpha'), noReadout: true },
          { label: 'Alpha, aborted', color: C.abort, dash: '5 3', points: P(tl.aborted, 'alpha'), noReadout: true },
        ],
      },
    ],
  });
  plot.classList.remove('empty');
  plot.replaceChildren(svg);
}

function landingTimeline(resp) {
  const r = resp.result;
  const s = r.segments;
  const seg = historyRows(r.history);
  const hw = Math.max(0, resp.conditions?.headwind_kt ?? 0);
  const td = r.touchdown || {};
  const obstacleHeight = resp.rules?.obstacle_height_ft ?? 50;
  const air = [
    { t: 0, d: 0, v: r.approach_speed_kt, h: obstacleHeight },
    { t: r.air_time_s, d: r.air_distance_ft, v: r.approach_speed_kt, h: 0 },
  ];
  const nose = track(seg(6), {
    backward: false, duration: s.nosedown_time_s, length: s.nosedown_distance_ft, t0: r.air_time_s, d0: r.air_distance_ft,
    start: { v: r.approach_speed_kt, theta: td.theta_deg }, end: { v: s.nosedown_speed_kt, theta: 0 },
  });
  const brake = track(seg(8), {
    backward: false, duration: s.braking_time_s, length: s.braking_distance_ft, t0: r.air_time_s + s.nosedown_time_s,
    d0: r.air_distance_ft + s.nosedown_distance_ft, start: { v: s.nosedown_speed_kt }, end: { v: hw },
  });
  return { air, nose, brake, ttd: r.air_time_s, tnd: r.air_time_s + s.nosedown_time_s, tstop: r.total_time_s };
}

function renderLandingChart(resp) {
  const fig = $('landing-chart');
  const plot = fig.querySelector('.plot');
  const r = resp.result;
  if (!r.history || !(r.total_time_s > 0))
    return resetPlot('landing-chart', `No time history: the landing ended with status ${r.status.replaceAll('_', ' ')}.`);
  const tl = landingTimeline(resp);
  const P = (pts, key) => pts.map((p) => [p.t, p[key]]);
  const ground = [...tl.nose, ...tl.brake.slice(1)];
  const svg = lineChart({
    title: 'Landing time history: speed and distance against time from the obstacle',
    width: 820,
    x: { label: 'Time from the obstacle (s)' },
    legend: [
      { label: 'Air, obstacle to touchdown', color: C.run },
      { label: 'Ground roll, touchdown to stop', color: C.abort },
    ],
    events: [
      { x: tl.ttd, label: `Touchdown ${ft(r.air_distance_ft)} ft`, color: C.ink },
      { x: tl.tnd, label: `Nosedown ${kt(r.segments.nosedown_speed_kt)} kt`, color: C.grey },
      { x: tl.tstop, label: `Stop ${ft(r.total_distance_ft)} ft`, color: C.abort },
    ],
    panels: [
      {
        height: 170, y: { label: 'Airspeed (kt)', short: 'kt', zero: true },
        series: [
          { label: 'Air', color: C.run, points: P(tl.air, 'v') },
          { label: 'Ground', color: C.abort, points: P(ground, 'v') },
        ],
      },
      {
        height: 170, y: { label: 'Distance (ft)', short: 'ft', zero: true },
        series: [
          { label: 'Air', color: C.run, points: P(tl.air, 'd') },
          { label: 'Ground', color: C.abort, points: P(ground, 'd') },
        ],
      },
    ],
  });
  plot.classList.remove('empty');
  plot.replaceChildren(svg);
}

// ---------------------------------------------------------------- charts
const ALT_COLORS = ['#1d5fb4', '#d4691c', '#2e7d4f', '#7b4fb3', '#b3261e', '#0f8a8a', '#8a6d0f', '#555'];
const DASHES = [undefined, '7 4', '2 3', '10 3 2 3', '4 2', '1 3'];
const pick = (list, i) => list[i % list.length];

function atmName(a) {
  return a.day === 'temperature' ? `${fmt(a.temperature_F, 0)} °F` : `${a.day} day`;
}

function progress(done, total, text) {
  const box = $('sweep-progress');
  const bar = box.querySelector('progress');
  bar.hidden = total === 0;
  bar.max = Math.max(1, total);
  bar.value = done;
  box.querySelector('.label').textContent = text;
  box.dataset.done = String(done);
  box.dataset.total = String(total);
}

// A /v1/charts request for some altitudes of the sweep; the weight limits when a distance available is given.
function chartsRequest(base, sweep, altitudes) {
  const body = {
    aircraft_id: base.aircraft_id,
    weights_lb: sweep.weights,
    runway_altitudes_ft: altitudes,
    atmospheres: sweep.atmospheres,
    takeoff_rules: base.takeoff_rules,
    landing_rules: base.landing_rules,
    accuracy: base.accuracy,
  };
  if (base.conditions.headwind_kt !== undefined) body.headwind_kt = base.conditions.headwind_kt;
  const limits = base.limits;
  for (const phase of limits.asked) body[PHASES[phase].available] = limits[PHASES[phase].available];
  if (limits.asked.length) Object.assign(body, { min_weight_lb: limits.min_weight_lb, max_weight_lb: limits.max_weight_lb });
  return body;
}

let lastCharts = null; // the whole sweep's /v1/charts request, for the CSV downloads

function enableCsv(weights, limits) {
  $('weight-csv').disabled = !weights;
  $('altitude-csv').disabled = !limits;
}

// One /v1/charts request per altitude (the server solves each curve once and
// keeps it, so the CSV of the whole sweep afterwards costs no solving).
async function runSweep(base, sweep, signal) {
  const curves = [];
  const total = sweep.altitudes.length;
  const limits = base.limits.asked.length > 0;
  lastCharts = null;
  enableCsv(false, false);
  progress(0, total, `0 of ${total} altitudes`);
  $('altitude-chart').dataset.state = limits ? 'running' : 'skipped';
  if (!limits) {
    resetPlot('altitude-chart', 'Give a runway length or landing distance available to chart the field-limited weight.');
    setText('altitude-note', '');
  }
  let answer;
  for (let i = 0; i < total; i++) {
    answer = await api('POST', '/v1/charts', chartsRequest(base, sweep, [sweep.altitudes[i]]), 'application/json', signal);
    answer.curves.forEach((c, j) => curves.push({ ...c, altIndex: i, atmIndex: j }));
    progress(i + 1, total, `${i + 1} of ${total} altitudes`);
    drawWeightChart(curves, sweep, base.conditions.weight_lb, answer.accuracy);
    if (limits) drawAltitudeChart(curves, sweep, base, answer.accuracy);
  }
  lastCharts = chartsRequest(base, sweep, sweep.altitudes);
  enableCsv(true, limits);
  $('weight-chart').dataset.state = 'done';
  if (limits) $('altitude-chart').dataset.state = 'done';
}

function chartLegend(curves, sweep) {
  const alts = [...new Set(curves.map((c) => c.altIndex))];
  const legend = alts.map((i) => ({ label: `Runway at ${fmt(sweep.altitudes[i], 0)} ft`, color: pick(ALT_COLORS, i), marker: true }));
  if (sweep.atmospheres.length > 1)
    sweep.atmospheres.forEach((a, j) => legend.push({ label: atmName(a), color: C.grey, dash: pick(DASHES, j) }));
  return legend;
}

function drawChart(figId, spec) {
  const plot = $(figId).querySelector('.plot');
  plot.classList.remove('empty');
  plot.replaceChildren(lineChart({ width: 820, ...spec }));
}

function drawWeightChart(curves, sweep, weight, accuracy) {
  const several = sweep.atmospheres.length > 1;
  const skipped = [];
  const series = (phase, key) =>
    curves.map((c) => {
      const name = several ? `${fmt(c.runway_altitude_ft, 0)} ft, ${atmName(c.atmosphere)}` : `${fmt(c.runway_altitude_ft, 0)} ft`;
      const pts = [];
      for (const p of c.points) {
        const res = p[phase];
        if (res && STATUS_OK.has(res.status) && Number.isFinite(res[key])) pts.push([p.weight_lb, res[key]]);
        else if (res) skipped.push(`${phase} ${lb(p.weight_lb)} lb at ${name}: ${res.status}`);
      }
      return { label: name, color: pick(ALT_COLORS, c.altIndex), dash: pick(DASHES, c.atmIndex), points: pts, markers: true };
    });
  const lo = Math.min(...sweep.weights), hi = Math.max(...sweep.weights);
  const events = Number.isFinite(weight) && weight >= lo && weight <= hi ? [{ x: weight, label: `This case ${lb(weight)} lb`, color: C.ink }] : [];
  drawChart('weight-chart', {
    title: 'Balanced field length and landing distance against weight',
    x: { label: 'Gross weight (lb)', format: lb },
    legend: chartLegend(curves, sweep),
    events,
    panels: [
      { height: 190, y: { label: 'Balanced field (ft)', short: 'ft' }, series: series('takeoff', 'balanced_field_length_ft') },
      { height: 190, y: { label: 'Landing total (ft)', short: 'ft' }, series: series('landing', 'total_distance_ft') },
    ],
  });
  setText('sweep-note', (skipped.length
    ? `Not plotted (no converged answer): ${skipped.join('; ')}.`
    : 'Balanced field length (larger of continued and aborted) and total landing distance over the obstacle; every case converged.') +
    ` Accuracy: ${accuracyText(accuracy)}.`);
}

// The field-limited weight of each curve against its altitude: one panel per phase asked, one line per atmosphere.
function drawAltitudeChart(curves, sweep, base, accuracy) {
  const L = base.limits;
  const notes = {
    none: ['No weight in the range fits (not plotted)', []],
    all: [`The whole range fits (the limit lies above ${lb(L.max_weight_lb)} lb)`, []],
    jump: ['The distance jumps at the limit (no weight puts it within a foot)', []],
    late: ['The compute deadline cut the search', []],
  };
  const panels = base.limits.asked.map((phase) => {
    const P = PHASES[phase];
    const series = sweep.atmospheres.map((a, j) => {
      const pts = [];
      for (const c of curves.filter((c) => c.atmIndex === j)) {
        const w = c[`${phase}_weight_limit`];
        if (!w) continue;
        const where = `${phase} at ${fmt(c.runway_altitude_ft, 0)} ft, ${atmName(c.atmosphere)}`;
        if (w.weight_lb != null) pts.push([c.runway_altitude_ft, w.weight_lb]);
        else notes.none[1].push(where);
        if (w.status === 'max_weight_fits') notes.all[1].push(where);
        if (w.distance_jumps) notes.jump[1].push(where);
        if (w.status === 'deadline_exceeded') notes.late[1].push(where);
      }
      pts.sort((p, q) => p[0] - q[0]);
      return { label: `${P.title}, ${atmName(a)}`, color: pick(ALT_COLORS, j), points: pts, markers: true };
    });
    return { height: 190, y: { label: `${P.title} weight limit (lb)`, short: 'lb' }, series };
  });
  const h = base.conditions.runway_altitude_ft ?? 0;
  const alts = curves.map((c) => c.runway_altitude_ft);
  const events = h >= Math.min(...alts) && h <= Math.max(...alts) ? [{ x: h, label: `This case ${fmt(h, 0)} ft`, color: C.ink }] : [];
  drawChart('altitude-chart', {
    title: 'Field-limited weight against runway altitude',
    x: { label: 'Runway altitude (ft)', format: (v) => fmt(v, 0) },
    legend: sweep.atmospheres.map((a, j) => ({ label: atmName(a), color: pick(ALT_COLORS, j), marker: true })),
    events,
    panels,
  });
  setText('altitude-caption', base.limits.asked.map((phase) => `${PHASES[phase].availableName} ${lb(L[PHASES[phase].available])} ft`).join(', ') +
    `; weights searched ${lb(L.min_weight_lb)} to ${lb(L.max_weight_lb)} lb`);
  const said = Object.values(notes).filter(([, places]) => places.length).map(([what, places]) => `${what}: ${places.join('; ')}.`);
  setText('altitude-note', [...said, `Accuracy: ${accuracyText(accuracy)}.`].join(' '));
}

async function downloadCsv(table) {
  if (!lastCharts) return;
  const query = table === 'weight-limits' ? '?format=csv&table=weight-limits' : '?format=csv';
  try {
    const { text, type } = await send('POST', `/v1/charts${query}`, lastCharts, { accept: 'text/csv' });
    const url = URL.createObjectURL(new Blob([text], { type: type || 'text/csv' }));
    const a = document.createElement('a');
    a.href = url;
    a.download = table === 'weight-limits' ? 'milstol-weight-limits.csv' : 'milstol-chart.csv';
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 60000);
  } catch (e) {
    if (!(e instanceof ApiProblem)) throw e;
    showProblem('charts-csv', e.problem);
  }
}

// ---------------------------------------------------------------- running
let current = null;

function syncVisibility() {
  $('c-temperature_F-row').hidden = $('c-atmosphere').value !== 'temperature';
  $('a-tolerance-row').hidden = $('a-mode').value !== 'converged';
}

function setBusy(busy) {
  document.body.classList.toggle('busy', busy);
  $('run').disabled = busy;
  $('run').textContent = busy ? 'Running…' : 'Run';
}

function phaseRequest(base, phase, extra = {}) {
  return { aircraft_id: base.aircraft_id, conditions: base.conditions, rules: base[PHASES[phase].rulesKey], ...extra, accuracy: base.accuracy };
}

function weightLimitRequest(base, phase) {
  const P = PHASES[phase];
  const L = base.limits;
  const { weight_lb, ...conditions } = base.conditions; // the weight is what it finds
  const body = { ...phaseRequest(base, phase), conditions, [P.available]: L[P.available], min_weight_lb: L.min_weight_lb, max_weight_lb: L.max_weight_lb };
  if (phase === 'takeoff' && L.min_climb_rate_fpm !== undefined) body.min_climb_rate_fpm = L.min_climb_rate_fpm;
  return body;
}

// Sends one request per phase together, renders each answer and shows each
// problem under the kind `${phase}${suffix}`. Returns 'done' or 'error'
// (undefined when a newer run took over).
async function runPhases({ phases, path, body, render, clear, suffix = '', card, signal }) {
  if (card) $(card).dataset.state = 'running';
  const answers = await Promise.allSettled(phases.map((phase) => api('POST', path(phase), body(phase), 'application/json', signal)));
  if (signal.aborted) return undefined;
  let state = 'done';
  answers.forEach((a, i) => {
    const phase = phases[i];
    if (a.status === 'fulfilled') return render(phase, a.value);
    clear(phase);
    if (!(a.reason instanceof ApiProblem)) throw a.reason;
    showProblem(`${phase}${suffix}`, a.reason.problem);
    state = 'error';
  });
  if (card) $(card).dataset.state = state;
  return state;
}

function runLimits(base, signal) {
  const asked = base.limits.asked;
  for (const phase of PHASE_LIST)
    if (!asked.includes(phase)) clearLimit(phase, `Not asked: give the ${PHASES[phase].availableName}.`);
  if (!asked.length) {
    $('limit-card').dataset.state = 'skipped';
    showAccuracy('limit-accuracy', null);
    return Promise.resolve();
  }
  return runPhases({
    phases: asked, path: (p) => `/v1/${p}/weight-limit`, body: (p) => weightLimitRequest(base, p), suffix: '-weight-limit',
    render: renderLimit, clear: (p) => clearLimit(p, 'No answer: see the message above.'), card: 'limit-card', signal,
  });
}

function runSensitivities(base, signal) {
  return runPhases({
    phases: PHASE_LIST, path: (p) => `/v1/${p}/sensitivities`, body: (p) => phaseRequest(base, p), suffix: '-sensitivities',
    render: renderSensitivities, clear: clearSensitivities, card: 'sens-card', signal,
  });
}

async function runCharts(base, sweep, signal) {
  try {
    await runSweep(base, sweep, signal);
  } catch (e) {
    if (e.name === 'AbortError') return;
    if (!(e instanceof ApiProblem)) throw e;
    showProblem('charts', e.problem);
    const drawn = $('sweep-progress').dataset.done !== '0'; // this run's curves so far stay
    progress(0, 0, 'failed');
    for (const id of ['weight-chart', 'altitude-chart']) {
      if ($(id).dataset.state !== 'running') continue;
      $(id).dataset.state = 'error';
      if (!drawn) resetPlot(id, 'The chart request failed: see the message above.');
    }
  }
}

const ANALYSES = ['weight-chart', 'altitude-chart', 'limit-card', 'sens-card'];

function skipAnalyses() {
  progress(0, 0, '');
  resetPlot('weight-chart', 'Weight sweep not run: fix the inputs named above first.');
  resetPlot('altitude-chart', 'Not run: fix the inputs named above first.');
  setText('sweep-note', '');
  setText('altitude-note', '');
  enableCsv(false, false);
  for (const phase of PHASE_LIST) {
    clearLimit(phase);
    clearSensitivities(phase);
  }
  for (const id of ['limit-accuracy', 'sens-accuracy']) showAccuracy(id, null);
  for (const id of ANALYSES) $(id).dataset.state = 'skipped';
}

async function runAll() {
  if (current) current.abort();
  const controller = new AbortController();
  current = controller;
  const signal = controller.signal;
  clearProblems();
  let base;
  let sweep;
  try {
    base = {
      aircraft_id: $('aircraft').value,
      conditions: readConditions(),
      ...Object.fromEntries(PHASE_LIST.map((p) => [PHASES[p].rulesKey, readObject(PHASES[p].prefix, PHASES[p].defs)])),
      accuracy: readAccuracy(),
      limits: readLimits(),
    };
    sweep = readSweep();
  } catch (e) {
    if (!(e instanceof InputError)) throw e;
    showProblem('input', { title: 'Check this input', detail: `${fieldName(e.inputId)}: ${e.message}`, inputId: e.inputId });
    return;
  }
  setBusy(true);
  document.body.dataset.state = 'running';
  for (const id of ANALYSES) $(id).dataset.state = 'running';
  const state = await runPhases({
    phases: PHASE_LIST, path: (p) => `/v1/${p}`, body: (p) => phaseRequest(base, p, { options: { history: 'all' } }), signal,
    render: (p, resp) => {
      PHASES[p].render(resp);
      PHASES[p].renderChart(resp);
      showAccuracy(`${p}-accuracy`, resp.accuracy);
    },
    clear: (p) => {
      PHASES[p].clear();
      resetPlot(PHASES[p].chartId, `No time history: the ${p} request failed.`);
      setStatus(`${p}-status`, 'error');
      showAccuracy(`${p}-accuracy`, null);
    },
  });
  if (!state) return;
  if (state === 'error') {
    skipAnalyses();
  } else {
    const done = await Promise.allSettled([runLimits(base, signal), runSensitivities(base, signal), runCharts(base, sweep, signal)]);
    if (signal.aborted) return;
    const failure = done.find((d) => d.status === 'rejected' && d.reason?.name !== 'AbortError');
    if (failure) throw failure.reason;
  }
  if (current === controller) {
    setBusy(false);
    document.body.dataset.state = 'done';
    current = null;
  }
}

function fillSample() {
  $('aircraft').value = SAMPLE_ID;
  const set = (id, v) => ($(id).value = v ?? '');
  for (const [prefix, defs] of [['t', TAKEOFF], ['l', LANDING], ['w', LIMITS], ['s', SWEEP]])
    for (const [key, , , , , value] of defs) set(`${prefix}-${key}`, value);
  set('c-weight_lb', 135000);
  set('c-runway_altitude_ft', 2500);
  set('c-atmosphere', 'hot');
  set('c-temperature_F', '');
  set('c-headwind_kt', '');
  syncVisibility();
}

function init() {
  buildFields('conditions-fields', 'c', CONDITIONS);
  buildFields('takeoff-fields', 't', TAKEOFF);
  buildFields('landing-fields', 'l', LANDING);
  buildFields('accuracy-fields', 'a', ACCURACY);
  buildFields('limit-fields', 'w', LIMITS);
  buildFields('sweep-fields', 's', SWEEP);
  buildSensitivityRows();
  syncVisibility();
  for (const id of ['c-atmosphere', 'a-mode']) $(id).addEventListener('change', syncVisibility);
  $('weight-csv').addEventListener('click', () => downloadCsv('points').catch(reportBug));
  $('altitude-csv').addEventListener('click', () => downloadCsv('weight-limits').catch(reportBug));
  $('inputs').addEventListener('submit', (e) => {
    e.preventDefault();
    runAll().catch(reportBug);
  });
  $('sample').addEventListener('click', () => {
    fillSample();
    runAll().catch(reportBug);
  });
  $('aircraft-file').addEventListener('change', (e) => {
    const f = e.target.files[0];
    if (f) uploadAircraft(f).catch(reportBug).finally(() => (e.target.value = ''));
  });
  $('deck-file').addEventListener('change', (e) => {
    const f = e.target.files[0];
    if (f) uploadDeck(f).catch(reportBug).finally(() => (e.target.value = ''));
  });
  progress(0, 0, '');
  loadAircraftList().finally(() => (document.body.dataset.ready = 'true'));
}

function reportBug(e) {
  if (e && e.name === 'AbortError') return;
  setBusy(false);
  document.body.dataset.state = 'done';
  showProblem('input', { title: 'The page failed', detail: String((e && e.stack) || e) });
}

init();
