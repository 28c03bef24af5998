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
const SWEEP = [
  ['weight_from', 'Weights from', '', 'lb', 'required', 110000],
  ['weight_to', 'to', '', 'lb', 'required', 150000],
  ['weight_step', 'in steps of', '', 'lb', 'required', 5000],
  ['altitudes', 'Runway altitudes', '', 'ft', 'e.g. 0, 2500, 5000', '0, 2500, 5000'],
];
const ATMOSPHERES = [
  ['standard', 'Standard day (1962 US)'],
  ['tropic', 'MIL-STD-210A tropic day'],
  ['polar', 'MIL-STD-210A polar day'],
  ['hot', 'MIL-STD-210A hot day'],
  ['cold', 'MIL-STD-210A cold day'],
  ['temperature', 'Temperature (°F)'],
];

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
    let input;
    if (key === 'atmosphere') {
      input = document.createElement('select');
      for (const [v, text] of ATMOSPHERES) input.add(new Option(text, v));
      row.classList.add('wide');
    } else {
      input = document.createElement('input');
      input.type = key === 'altitudes' ? 'text' : 'number';
      if (key === 'altitudes') row.classList.add('text');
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
      h.textContent = hint;
      row.append(h);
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
  return { weights, altitudes };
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
  if (a === 'rules') return kind === 'takeoff' ? `t-${b}` : `l-${b}`;
  if (a === 'takeoff_rules') return `t-${b}`;
  if (a === 'landing_rules') return `l-${b}`;
  if (a === 'weights_lb') return 's-weight_from';
  if (a === 'runway_altitudes_ft') return 's-altitudes';
  if (a === 'headwinds_kt') return 'c-headwind_kt';
  if (a === 'atmospheres') return c === 'temperature_F' ? 'c-temperature_F' : 'c-atmosphere';
  return null;
}

const KIND_NAMES = {
  takeoff: 'Takeoff', landing: 'Landing', matrix: 'Weight sweep', 'aircraft-upload': 'Aircraft upload',
  deck: 'Deck', aircraft: 'Aircraft list', input: 'Input',
};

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
  const extra = [];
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
  const inputId = problem.inputId || inputForPointer(kind, problem.pointer);
  const input = inputId && $(inputId);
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

async function api(method, path, body, contentType = 'application/json', signal) {
  let res;
  try {
    res = await fetch(path, {
      method,
      headers: body === undefined ? {} : { 'Content-Type': contentType },
      body: body === undefined ? undefined : typeof body === 'string' ? body : JSON.stringify(body),
      signal,
    });
  } catch (e) {
    if (e.name === 'AbortError') throw e;
    throw new ApiProblem({ title: 'The server could not be reached', detail: String(e.message || e) });
  }
  const text = await res.text();
  let json = null;
  try {
    json = text ? JSON.parse(text) : null;
  } catch {
    /* not JSON */
  }
  if (!res.ok) {
    throw new ApiProblem(json && typeof json === 'object' ? json : { status: res.status, title: res.statusText, detail: text });
  }
  return json;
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
  const prefix = run.takeoff_rules ? 't' : 'l';
  const defs = run.takeoff_rules ? TAKEOFF : LANDING;
  for (const [key] of defs) if (key in rules) $(`${prefix}-${key}`).value = rules[key];
  const c = (run.cases || [])[0];
  if (c) {
    $('c-weight_lb').value = c.weight_lb;
    $('c-runway_altitude_ft').value = c.runway_altitude_ft;
    $('c-headwind_kt').value = c.headwind_kt;
    $('c-atmosphere').value = c.atmosphere.day;
    $('c-temperature_F').value = c.atmosphere.temperature_F ?? '';
    syncTemperature();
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

// ---------------------------------------------------------------- weight sweep
const ALT_COLORS = ['#1d5fb4', '#d4691c', '#2e7d4f', '#7b4fb3', '#b3261e', '#0f8a8a', '#8a6d0f', '#555'];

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

async function runSweep(base, sweep, signal) {
  const plot = $('weight-chart').querySelector('.plot');
  const results = [];
  const total = sweep.altitudes.length;
  progress(0, total, `0 of ${total} altitudes`);
  for (let i = 0; i < total; i++) {
    const alt = sweep.altitudes[i];
    const body = {
      aircraft_id: base.aircraft_id,
      weights_lb: sweep.weights,
      runway_altitudes_ft: [alt],
      atmospheres: [base.conditions.atmosphere],
      takeoff_rules: base.takeoff_rules,
      landing_rules: base.landing_rules,
    };
    if (base.conditions.headwind_kt !== undefined) body.headwinds_kt = [base.conditions.headwind_kt];
    const r = await api('POST', '/v1/performance/matrix', body, 'application/json', signal);
    results.push({ alt, cases: r.cases });
    progress(i + 1, total, `${i + 1} of ${total} altitudes`);
    drawWeightChart(results, base.conditions.weight_lb, plot);
  }
  $('weight-chart').dataset.state = 'done';
}

function drawWeightChart(results, weight, plot) {
  const skipped = [];
  const series = (phase, key) =>
    results.map((r, i) => {
      const pts = [];
      for (const c of r.cases) {
        const res = c[phase];
        if (res && STATUS_OK.has(res.status) && Number.isFinite(res[key])) pts.push([c.weight_lb, res[key]]);
        else if (res) skipped.push(`${phase} ${fmt(c.weight_lb, 0)} lb at ${fmt(r.alt, 0)} ft: ${res.status}`);
      }
      return { label: `${fmt(r.alt, 0)} ft`, color: ALT_COLORS[i % ALT_COLORS.length], points: pts, markers: true };
    });
  const weights = results.flatMap((r) => r.cases.map((c) => c.weight_lb));
  const lo = Math.min(...weights), hi = Math.max(...weights);
  const events = Number.isFinite(weight) && weight >= lo && weight <= hi ? [{ x: weight, label: `This case ${fmt(weight, 0)} lb`, color: '#333' }] : [];
  const svg = lineChart({
    title: 'Balanced field length and landing distance against weight',
    width: 820,
    x: { label: 'Gross weight (lb)', format: (v) => fmt(v, 0) },
    legend: results.map((r, i) => ({ label: `Runway at ${fmt(r.alt, 0)} ft`, color: ALT_COLORS[i % ALT_COLORS.length], marker: true })),
    events,
    panels: [
      { height: 190, y: { label: 'Balanced field (ft)', short: 'ft' }, series: series('takeoff', 'balanced_field_length_ft') },
      { height: 190, y: { label: 'Landing total (ft)', short: 'ft' }, series: series('landing', 'total_distance_ft') },
    ],
  });
  plot.classList.remove('empty');
  plot.replaceChildren(svg);
  $('sweep-note').textContent = skipped.length
    ? `Not plotted (no converged answer): ${skipped.join('; ')}.`
    : 'Balanced field length (larger of continued and aborted) and total landing distance over the obstacle; every case converged.';
}

// ---------------------------------------------------------------- running
let current = null;

function syncTemperature() {
  const on = $('c-atmosphere').value === 'temperature';
  $('c-temperature_F-row').hidden = !on;
}

function setBusy(busy) {
  document.body.classList.toggle('busy', busy);
  $('run').disabled = busy;
  $('run').textContent = busy ? 'Running…' : 'Run';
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
    const conditions = readConditions();
    const takeoff_rules = readObject('t', TAKEOFF);
    const landing_rules = readObject('l', LANDING);
    base = { aircraft_id: $('aircraft').value, conditions, takeoff_rules, landing_rules };
    sweep = readSweep();
  } catch (e) {
    if (!(e instanceof InputError)) throw e;
    const label = document.querySelector(`label[for="${e.inputId}"]`)?.firstChild?.textContent?.trim() || e.inputId;
    showProblem('input', { title: 'Check this input', detail: `${label}: ${e.message}`, inputId: e.inputId });
    return;
  }
  setBusy(true);
  document.body.dataset.state = 'running';
  $('weight-chart').dataset.state = 'running';
  const options = { history: 'all' };
  const takeoffReq = { aircraft_id: base.aircraft_id, conditions: base.conditions, rules: base.takeoff_rules, options };
  const landingReq = { aircraft_id: base.aircraft_id, conditions: base.conditions, rules: base.landing_rules, options };
  const [to, ld] = await Promise.allSettled([
    api('POST', '/v1/takeoff', takeoffReq, 'application/json', signal),
    api('POST', '/v1/landing', landingReq, 'application/json', signal),
  ]);
  if (signal.aborted) return;
  let failed = false;
  if (to.status === 'fulfilled') {
    renderTakeoff(to.value);
    renderTakeoffChart(to.value);
  } else {
    failed = true;
    clearTakeoff();
    resetPlot('takeoff-chart', 'No time history: the takeoff request failed.');
    setStatus('takeoff-status', 'error');
    if (to.reason instanceof ApiProblem) showProblem('takeoff', to.reason.problem);
    else throw to.reason;
  }
  if (ld.status === 'fulfilled') {
    renderLanding(ld.value);
    renderLandingChart(ld.value);
  } else {
    failed = true;
    clearLanding();
    resetPlot('landing-chart', 'No time history: the landing request failed.');
    setStatus('landing-status', 'error');
    if (ld.reason instanceof ApiProblem) showProblem('landing', ld.reason.problem);
    else throw ld.reason;
  }
  if (failed) {
    progress(0, 0, '');
    resetPlot('weight-chart', 'Weight sweep not run: fix the inputs named above first.');
    $('sweep-note').textContent = '';
    $('weight-chart').dataset.state = 'skipped';
  } else {
    try {
      await runSweep(base, sweep, signal);
    } catch (e) {
      if (e.name === 'AbortError') return;
      if (!(e instanceof ApiProblem)) throw e;
      showProblem('matrix', e.problem);
      $('weight-chart').dataset.state = 'error';
      progress(0, 0, 'failed');
      if (!$('weight-chart').querySelector('svg')) resetPlot('weight-chart', 'The weight sweep failed: see the message above.');
    }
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
  for (const [prefix, defs] of [['t', TAKEOFF], ['l', LANDING], ['s', SWEEP]])
    for (const [key, , , , , value] of defs) set(`${prefix}-${key}`, value);
  set('c-weight_lb', 135000);
  set('c-runway_altitude_ft', 2500);
  set('c-atmosphere', 'hot');
  set('c-temperature_F', '');
  set('c-headwind_kt', '');
  syncTemperature();
}

function init() {
  buildFields('conditions-fields', 'c', CONDITIONS);
  buildFields('takeoff-fields', 't', TAKEOFF);
  buildFields('landing-fields', 'l', LANDING);
  buildFields('sweep-fields', 's', SWEEP);
  syncTemperature();
  $('c-atmosphere').addEventListener('change', syncTemperature);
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
