// MILSTOL mission planner: the page's wiring and the run flow; the modules it imports do the rest.
import { $, setText } from './dom.js';
import { ApiProblem, api } from './http.js';
import { clearProblems, showProblem } from './problems.js';
import { CONDITIONS, RUNWAY, UNITS, RULE_SET, TAKEOFF, LANDING, ACCURACY, LIMITS, SWEEP, buildFields, loadFieldSchema, syncVisibility, describeInput } from './fields.js';
import { PHASES, PHASE_LIST } from './phases.js';
import { InputError, readCase, valuesSource } from './inputs.js';
import { checkAll, watchTyping } from './typing.js';
import { setStatus } from './results.js';
import { resetPlot } from './histories.js';
import { accuracyText, showAccuracy, clearLimit, renderLimit, buildSensitivityRows, clearSensitivities, renderSensitivities, labelSensitivities } from './analyses.js';
import { SAMPLE_ID, loadAircraftList, uploadAircraft, uploadDeck, describeAircraft, ensureAircraft } from './aircraft.js';
import { progress, enableCsv, runSweep, redrawSweep, forgetSweep, downloadCsv } from './sweep.js';
import { HISTORY, phaseRequest, weightLimitRequest, toldAsked, toldRequest, toldWeightLimitRequest, solveSummary } from './requests.js';
import { renderTold, clearTold, setToldState } from './told.js';
import { rememberStart, formValues, caseOnly, linkTo, writeUrl, readUrl, applyValues } from './scenario.js';
import { setApiText, showUnits, watchUnits } from './units.js';
import { pin, unpin, pinnedValues, renderCompare } from './compare.js';

let current = null; // the run in flight
let shown = null; // {values, outcome} of the case whose figures are on the page
let onPage = null; // the answers of the run whose figures are on the cards, filled as they come (for a change of units)

function setBusy(busy) {
  document.body.classList.toggle('busy', busy);
  $('run').disabled = busy;
  $('run').textContent = busy ? 'Running…' : 'Run';
}

// The figures on the page belong to the inputs they were computed for: when the inputs move on, say so.
function markStale() {
  const stale = Boolean(shown?.outcome) && document.body.dataset.state !== 'running' && JSON.stringify(caseOnly(formValues())) !== JSON.stringify(caseOnly(shown.values));
  document.body.dataset.stale = String(stale);
  $('stale').hidden = !stale;
  if (stale) setToldState('stale');
  else if (shown?.told) setToldState(shown.told);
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

function runLimits(base, outcome, signal) {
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
    render: (p, resp) => {
      outcome.limits[p] = resp;
      renderLimit(p, resp);
    },
    clear: (p) => clearLimit(p, 'No answer: see the message above.'), card: 'limit-card', signal,
  });
}

// The server's TOLD card and its weight limit, on a runway that declares TORA under the military rules.
const TOLD = { told: ['/v1/told', toldRequest, 'told'], 'told-weight-limit': ['/v1/told/weight-limit', toldWeightLimitRequest, 'toldLimit'] };

function runTold(base, outcome, signal) {
  if (!toldAsked(base)) return Promise.resolve();
  return runPhases({
    phases: Object.keys(TOLD), path: (k) => TOLD[k][0], body: (k) => TOLD[k][1](base), signal,
    render: (k, resp) => (outcome[TOLD[k][2]] = resp), clear: () => {},
  });
}

function runSensitivities(base, outcome, signal) {
  return runPhases({
    phases: PHASE_LIST, path: (p) => `/v1/${p}/sensitivities`, body: (p) => phaseRequest(base, p), suffix: '-sensitivities',
    render: (p, resp) => {
      outcome.sensitivities[p] = resp;
      renderSensitivities(p, resp);
    },
    clear: clearSensitivities, card: 'sens-card', signal,
  });
}

async function runCharts(base, sweep, signal) {
  try {
    await runSweep(base, sweep, signal);
  } catch (e) {
    if (e.name === 'AbortError') return;
    if (!(e instanceof ApiProblem)) throw e;
    showProblem('charts', e.problem);
    forgetSweep();
    progress(0, 0, 'failed');
    for (const id of ['weight-chart', 'altitude-chart']) {
      if ($(id).dataset.state !== 'running') continue;
      $(id).dataset.state = 'error';
      resetPlot(id, 'The chart request failed: see the message above.');
    }
  }
}

const ANALYSES = ['weight-chart', 'altitude-chart', 'limit-card', 'sens-card'];

function skipAnalyses(why) {
  progress(0, 0, '');
  resetPlot('weight-chart', `Weight sweep not run: ${why}.`);
  resetPlot('altitude-chart', `Not run: ${why}.`);
  setText('sweep-note', '');
  setText('altitude-note', '');
  forgetSweep();
  enableCsv(false, false);
  for (const phase of PHASE_LIST) {
    clearLimit(phase);
    clearSensitivities(phase);
  }
  for (const id of ['limit-accuracy', 'sens-accuracy']) showAccuracy(id, null);
  for (const id of ANALYSES) $(id).dataset.state = 'skipped';
}

// A phase's time-history chart, with the distance available when a weight limit is asked.
function drawHistory(phase, resp, base) {
  PHASES[phase].renderChart(resp, base.limits.asked.includes(phase) ? base.limits[PHASES[phase].available] : undefined);
}

function clearPhase(phase, why) {
  PHASES[phase].clear();
  resetPlot(PHASES[phase].chartId, `No time history: ${why}.`);
  showAccuracy(`${phase}-accuracy`, null);
}

// The inputs could not make a request: every input in the way is named, and no figure stays up.
function refuse(values, bad) {
  for (const [inputId, detail] of bad) showProblem('input', { local: true, inputId, detail });
  for (const phase of PHASE_LIST) {
    clearPhase(phase, 'fix the inputs named above');
    setStatus(`${phase}-status`, 'not_run');
  }
  skipAnalyses('fix the inputs named above');
  clearTold('refused', 'No TOLD card: the inputs named above must be fixed first.');
  shown = { values, told: 'refused' };
  onPage = null;
}

// Every input the form has wrong now, with its words; the first reading error when the checks pass.
function badInputs() {
  const bad = checkAll();
  if (bad.length) return { bad };
  try {
    return { kase: readCase() };
  } catch (e) {
    if (!(e instanceof InputError)) throw e;
    return { bad: [[e.inputId, e.message]] };
  }
}

async function runCase(signal) {
  clearProblems();
  const values = formValues();
  writeUrl(values, pinnedValues());
  const { bad, kase } = badInputs();
  if (bad) return refuse(values, bad);
  const { base, sweep } = kase;
  shown = { values };
  document.body.dataset.state = 'running';
  markStale();
  clearTold('running', 'Computing the case…');
  for (const id of ANALYSES) $(id).dataset.state = 'running';
  const outcome = { base, limits: {}, sensitivities: {}, link: linkTo(values), when: new Date().toISOString().replace('T', ' ').slice(0, 16) };
  onPage = outcome;
  const state = await runPhases({
    phases: PHASE_LIST, path: (p) => `/v1/${p}`, body: (p) => phaseRequest(base, p, { options: HISTORY }), signal,
    render: (p, resp) => {
      outcome[p] = resp;
      PHASES[p].render(resp);
      drawHistory(p, resp, base);
      showAccuracy(`${p}-accuracy`, resp.accuracy);
    },
    clear: (p) => {
      clearPhase(p, `the ${p} request failed`);
      setStatus(`${p}-status`, 'error');
    },
  });
  if (!state) return;
  if (state === 'error') {
    skipAnalyses('fix the inputs named above first');
    clearTold('refused', 'No TOLD card: the server refused the case (see the message above).');
    shown.told = 'refused';
    return;
  }
  outcome.accuracy = accuracyText(outcome.takeoff.accuracy);
  const told = Promise.all([runLimits(base, outcome, signal), runTold(base, outcome, signal)]).then(() => {
    if (signal.aborted) return;
    const s = renderTold(outcome);
    shown = { values, outcome, told: s.takeoff?.ok && s.landing?.ok ? 'current' : 'failed' };
    renderCompare(values, outcome);
  });
  const done = await Promise.allSettled([told, runSensitivities(base, outcome, signal), runCharts(base, sweep, signal)]);
  if (signal.aborted) return;
  const failure = done.find((d) => d.status === 'rejected' && d.reason?.name !== 'AbortError');
  if (failure) throw failure.reason;
}

// Runs the form's case; whatever happens, the run that is last clears the busy state.
async function runAll() {
  if (current) current.abort();
  const controller = new AbortController();
  current = controller;
  setBusy(true);
  try {
    await runCase(controller.signal);
  } finally {
    if (current === controller) {
      current = null;
      setBusy(false);
      document.body.dataset.state = 'done';
      markStale();
    }
  }
}

// The report's sample: its aircraft, conditions and rules on the 1973 runway (no runway inputs, the 1973 rule set).
function fillSample() {
  $('aircraft').value = SAMPLE_ID;
  $('landing-aircraft').value = '';
  const set = (id, v) => setApiText(id, v ?? '');
  for (const [prefix, defs] of [['c', CONDITIONS], ['r', RUNWAY], ['rules', RULE_SET], ['t', TAKEOFF], ['l', LANDING], ['w', LIMITS], ['s', SWEEP]])
    for (const [key, , , , , value] of defs) set(`${prefix}-${key}`, value);
  set('c-weight_lb', 135000);
  set('c-runway_altitude_ft', 2500);
  set('c-atmosphere', 'hot');
  syncVisibility();
  describeAircraft();
}

// The units changed: every input and every figure that echoes one is shown in them, drawn again from
// the answers on the page (no request); the case is the same.
function onUnits() {
  showUnits(describeInput);
  labelSensitivities();
  for (const p of PHASE_LIST) {
    const answer = onPage?.[p];
    if (answer) {
      PHASES[p].render(answer);
      drawHistory(p, answer, onPage.base);
    }
    if (onPage?.limits[p]) renderLimit(p, onPage.limits[p]);
    if (onPage?.sensitivities[p]) renderSensitivities(p, onPage.sensitivities[p]);
  }
  redrawSweep();
  if (!shown?.outcome) return;
  renderTold(shown.outcome);
  renderCompare(shown.values, shown.outcome);
  markStale();
}

function onEdit() {
  syncVisibility();
  writeUrl(formValues(), pinnedValues());
  markStale();
}

// The case in the URL, if any: the pinned one solved first, then the case itself run.
async function openLink() {
  const { values, pinned } = readUrl();
  if (pinned) {
    try {
      const { base } = readCase(valuesSource(pinned));
      pin(pinned, await solveSummary(base));
    } catch (e) {
      if (e instanceof ApiProblem) showProblem('scenario', e.problem);
      else if (e instanceof InputError) showProblem('scenario', { title: 'The pinned case in the link is not valid', detail: `${e.inputId} ${e.message}` });
      else throw e;
    }
  }
  if (!values) return;
  applyValues(values, ensureAircraft);
  showUnits(describeInput);
  describeAircraft();
  await runAll();
}

function wire() {
  for (const id of ['aircraft', 'landing-aircraft']) $(id).addEventListener('change', describeAircraft);
  for (const id of ['u-length', 'u-temperature', 'u-pressure']) $(id).addEventListener('change', onUnits);
  watchUnits($('inputs'));
  watchTyping($('inputs'));
  $('inputs').addEventListener('input', onEdit);
  $('inputs').addEventListener('change', onEdit);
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
  $('print').addEventListener('click', () => window.print());
  $('copy-link').addEventListener('click', () => {
    const link = linkTo(formValues(), pinnedValues());
    navigator.clipboard?.writeText(link).catch(() => {});
    $('copy-link').textContent = 'Link copied';
    setTimeout(() => ($('copy-link').textContent = 'Copy link'), 2000);
  });
  $('pin').addEventListener('click', () => {
    if (!shown?.outcome) return;
    pin(shown.values, shown.outcome);
    writeUrl(formValues(), pinnedValues());
    renderCompare(shown.values, shown.outcome);
  });
  $('unpin').addEventListener('click', () => {
    unpin();
    writeUrl(formValues(), null);
  });
  $('aircraft-file').addEventListener('change', (e) => {
    const f = e.target.files[0];
    if (f) uploadAircraft(f).catch(reportBug).finally(() => (e.target.value = ''));
  });
  $('deck-file').addEventListener('change', (e) => {
    const f = e.target.files[0];
    if (f) uploadDeck(f).catch(reportBug).finally(() => (e.target.value = ''));
  });
}

async function init() {
  await loadFieldSchema((path) => api('GET', path));
  buildFields('units-fields', 'u', UNITS);
  buildFields('conditions-fields', 'c', CONDITIONS);
  buildFields('runway-fields', 'r', RUNWAY);
  buildFields('rule-set-fields', 'rules', RULE_SET);
  buildFields('takeoff-fields', 't', TAKEOFF);
  buildFields('landing-fields', 'l', LANDING);
  buildFields('accuracy-fields', 'a', ACCURACY);
  buildFields('limit-fields', 'w', LIMITS);
  buildFields('sweep-fields', 's', SWEEP);
  buildSensitivityRows();
  syncVisibility();
  wire();
  progress(0, 0, '');
  await loadAircraftList();
  rememberStart();
  document.body.dataset.ready = 'true';
  await openLink();
}

function reportBug(e) {
  if (e && e.name === 'AbortError') return;
  setBusy(false);
  document.body.dataset.state = 'done';
  showProblem('input', { title: 'The page failed', detail: String((e && e.stack) || e) });
}

init().catch(reportBug);
