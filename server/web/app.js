// MILSTOL mission planner: the page's wiring and the run flow; the modules it imports do the rest.
import { $, setText } from './dom.js';
import { ApiProblem, api } from './http.js';
import { fieldName, clearProblems, showProblem } from './problems.js';
import { CONDITIONS, TAKEOFF, LANDING, ACCURACY, LIMITS, SWEEP, buildFields, loadFieldSchema, syncVisibility } from './fields.js';
import { PHASES, PHASE_LIST } from './phases.js';
import { InputError, readObject, readConditions, readAccuracy, readLimits, readSweep } from './inputs.js';
import { setStatus } from './results.js';
import { resetPlot } from './histories.js';
import { showAccuracy, clearLimit, renderLimit, buildSensitivityRows, clearSensitivities, renderSensitivities } from './analyses.js';
import { SAMPLE_ID, loadAircraftList, uploadAircraft, uploadDeck } from './aircraft.js';
import { progress, enableCsv, runSweep, downloadCsv } from './sweep.js';

let current = null;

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

async function init() {
  await loadFieldSchema((path) => api('GET', path));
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

init().catch(reportBug);
