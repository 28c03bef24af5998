// Browser test of the mission planner page: the real milstol-server binary,
// Debian's Chromium driven by playwright-core, and the API asked directly
// (node's fetch) for the answers the page must show (harness.mjs). This file
// holds the page's figures and analyses; the others it runs hold its states,
// charts, TOLD card, links, runway and rule set, phone layout and accessibility.
//
//   MILSTOL_SERVER_BINARY=build/server/milstol-server node --test page.test.mjs
//   node page.test.mjs build/server/milstol-server
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { h, SAMPLE, FAITHFUL, T, repo, artifacts, post, run, sample, sentTo, number, shown, chartTable, chartSeries } from './harness.mjs';
import { stateTests } from './states.mjs';
import { chartTests } from './charts.mjs';
import { toldTests } from './told.mjs';
import { linkTests } from './links.mjs';
import { phoneTests } from './phone.mjs';
import { accessibilityTests } from './accessibility.mjs';
import { runwayTests } from './runway.mjs';

const screenshot = path.join(artifacts, 'page.png');

test('the page loads from the server with the built-in aircraft and the sample rules prefilled', T, async () => {
  assert.match(await h.page.title(), /MILSTOL/);
  assert.equal(await h.page.locator('#aircraft').inputValue(), 'milstol-1973-sample');
  assert.equal(await h.page.locator('#t-vmcg_kt').inputValue(), '65');
  assert.equal(await h.page.locator('#t-vmca_kt').inputValue(), '85');
  assert.equal(await h.page.locator('#t-flap_deg').inputValue(), '25');
  assert.equal(await h.page.locator('#l-flap_deg').inputValue(), '50');
  assert.equal(await h.page.locator('#l-max_sink_rate_fps').inputValue(), '12');
  assert.equal(await h.page.locator('#t-rotation_rate_dps').getAttribute('placeholder'), '8', 'listing default shown');
});

test('the sample case shows the API answer for the same request', T, async () => {
  await sample();

  // The request the page sent is the report's sample.
  const sent = sentTo('/v1/takeoff').at(-1);
  assert.equal(sent.aircraft_id, SAMPLE.aircraft_id);
  assert.deepEqual(sent.conditions, SAMPLE.conditions);
  assert.deepEqual(sent.rules, SAMPLE.takeoff_rules);

  const takeoff = await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.takeoff_rules });
  assert.equal(takeoff.status, 200);
  const t = takeoff.json.result;
  assert.equal(number(await shown('v1-kt')), Number(t.v1_kt.toFixed(2)));
  assert.equal(number(await shown('balanced-field-ft')), Number(t.balanced_field_length_ft.toFixed(1)));
  assert.equal(number(await shown('vr-kt')), Number(t.vr_kt.toFixed(2)));
  assert.equal(number(await shown('vlof-kt')), Number(t.vlof_kt.toFixed(2)));
  assert.equal(number(await shown('aborted-distance-ft')), Number(t.aborted_distance_ft.toFixed(1)));
  assert.equal(Number(await shown('balance-iterations')), t.balance_iterations);
  assert.equal(await h.page.getByTestId('takeoff-status').getAttribute('data-status'), t.status);
  // The report's sample: V1 82.49 kt, balanced field about 2,405 ft.
  assert.equal(number(await shown('v1-kt')), 82.49);
  assert.ok(Math.abs(number(await shown('balanced-field-ft')) - 2405.4) < 0.5);

  const landing = await post('/v1/landing', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.landing_rules });
  assert.equal(landing.status, 200);
  const l = landing.json.result;
  assert.equal(number(await shown('landing-total-ft')), Number(l.total_distance_ft.toFixed(1)));
  assert.equal(number(await shown('approach-speed-kt')), Number(l.approach_speed_kt.toFixed(2)));
  assert.equal(number(await shown('glide-slope-deg')), Number(l.glide_slope_deg.toFixed(3)));
});

test('the takeoff history, landing history and weight charts are drawn with data', T, async () => {
  const takeoff = await chartSeries('takeoff-history-chart');
  assert.ok(takeoff.length >= 8, `takeoff chart series: ${JSON.stringify(takeoff)}`);
  for (const name of ['Airspeed, All engines (kt)', 'Airspeed, Continued (kt)', 'Airspeed, Aborted (kt)'])
    assert.ok(takeoff.some((s) => s.series === name && s.points >= 10), `series ${name} has points: ${JSON.stringify(takeoff)}`);
  const marks = await h.page.getByTestId('takeoff-history-chart').locator('.chart-events').textContent();
  for (const e of ['Engine failure V1', 'Rotation VR', 'Liftoff VLOF']) assert.ok(marks.includes(e), `event ${e} in ${marks}`);

  const landing = await chartSeries('landing-history-chart');
  assert.ok(landing.some((s) => s.series === 'Distance, Ground (ft)' && s.points >= 10), JSON.stringify(landing));
  const landingMarks = await h.page.getByTestId('landing-history-chart').locator('.chart-events').textContent();
  assert.ok(landingMarks.includes('Touchdown') && landingMarks.includes('Nosedown'), landingMarks);

  const weight = await chartSeries('weight-chart');
  assert.equal(weight.length, 6, 'three altitudes in two panels');
  for (const s of weight) assert.equal(s.points, 9, `nine weights from 110,000 to 150,000 lb: ${JSON.stringify(weight)}`);
  assert.equal((await shown('sweep-progress')).trim(), '3 of 3 altitudes');

  // The chart's point for 135,000 lb at 2,500 ft is the matrix answer.
  const m = await post('/v1/performance/matrix', {
    aircraft_id: SAMPLE.aircraft_id, weights_lb: [135000], runway_altitudes_ft: [2500], atmospheres: [{ day: 'hot' }],
    takeoff_rules: SAMPLE.takeoff_rules, landing_rules: SAMPLE.landing_rules,
  });
  assert.equal(m.status, 200);
  const table = await chartTable('weight-chart');
  const column = table.head.indexOf('Balanced field, 2,500 ft (ft)');
  assert.ok(column > 0, JSON.stringify(table.head));
  const row = table.rows.find((r) => r[0] === '135,000');
  assert.equal(row[column], Math.round(m.json.cases[0].takeoff.balanced_field_length_ft).toLocaleString('en-US'));

  mkdirSync(artifacts, { recursive: true });
  await h.page.evaluate(() => {
    for (const d of document.querySelectorAll('details.chart-table')) d.open = false;
    window.scrollTo(0, 0);
  });
  await h.page.screenshot({ path: screenshot, fullPage: true });
  assert.ok(readFileSync(screenshot).length > 10000);
});

// The sample's weight-limit query as the page sends it: the conditions without the weight.
const SITE = { runway_altitude_ft: 2500, atmosphere: { day: 'hot' } };
function limitRequest(phase, available, accuracy = FAITHFUL) {
  const takeoff = phase === 'takeoff';
  return {
    aircraft_id: SAMPLE.aircraft_id,
    conditions: SITE,
    rules: takeoff ? SAMPLE.takeoff_rules : SAMPLE.landing_rules,
    accuracy,
    [takeoff ? 'runway_length_available_ft' : 'landing_distance_available_ft']: available,
    min_weight_lb: 100000,
    max_weight_lb: 160000,
  };
}
const lbText = (v) => Math.round(v).toLocaleString('en-US');
const ftText = (v) => v.toLocaleString('en-US', { minimumFractionDigits: 1, maximumFractionDigits: 1 });

test('how heavy can I be: the field-limited weights are the API\'s, with the binding constraint in words', T, async () => {
  await h.page.waitForSelector('[data-testid="weight-limit-card"][data-state="done"]');
  for (const [phase, available, words] of [
    ['takeoff', 3200, 'Limited by the runway length: any heavier and the balanced field length would exceed the 3,200 ft available.'],
    ['landing', 1400, 'Limited by the landing distance: any heavier and the total landing distance would exceed the 1,400 ft available.'],
  ]) {
    const request = limitRequest(phase, available);
    // The page asked exactly this.
    assert.deepEqual(sentTo(`/v1/${phase}/weight-limit`).at(-1), request);
    const api = await post(`/v1/${phase}/weight-limit`, request);
    assert.equal(api.status, 200, JSON.stringify(api.json));
    const w = api.json.weight_limit;
    assert.equal(w.status, 'found');
    assert.equal(w.binding_constraint, 'field_length');
    assert.equal(w.distance_jumps, false, `${phase}: pick a distance where the search closes`);
    const shownWeight = h.page.getByTestId(`${phase}-limit-lb`);
    assert.equal(number(await shownWeight.textContent()), Math.round(w.weight_lb));
    assert.equal(Number(await shownWeight.getAttribute('data-value')), w.weight_lb);
    const binding = h.page.getByTestId(`${phase}-limit-binding`);
    assert.equal((await binding.textContent()).trim(), words);
    assert.equal(await binding.getAttribute('data-binding'), 'field_length');
    assert.match(await shown(`${phase}-limit-margin`), new RegExp(`margin ${ftText(w.margin_ft).replace('.', '\\.')} ft`));
    assert.equal((await shown(`${phase}-limit-message`)).trim(), '');
  }
  assert.equal(await h.page.getByTestId('limit-accuracy').getAttribute('data-mode'), 'faithful');

  // A runway where the balanced field jumps past it, and a landing distance the whole range fits.
  await h.page.locator('#w-runway_length_available_ft').fill('3000');
  await h.page.locator('#w-landing_distance_available_ft').fill('2500');
  await run();
  const jump = (await post('/v1/takeoff/weight-limit', limitRequest('takeoff', 3000))).json.weight_limit;
  assert.equal(jump.distance_jumps, true);
  assert.equal((await shown('takeoff-limit-message')).trim(),
    `No weight puts the field within a foot: the balanced field length jumps from ${ftText(jump.balanced_field_length_ft)} to ` +
    `${ftText(jump.next_balanced_field_length_ft)} ft at ${lbText(jump.next_weight_lb)} lb ` +
    '(a 1% raise of the liftoff speed, or one more balancing iteration).');
  assert.equal(number(await shown('takeoff-limit-lb')), Math.round(jump.weight_lb));
  const all = (await post('/v1/landing/weight-limit', limitRequest('landing', 2500))).json.weight_limit;
  assert.equal(all.status, 'max_weight_fits');
  assert.equal(await h.page.getByTestId('landing-limit').getAttribute('data-status'), 'max_weight_fits');
  assert.equal(number(await shown('landing-limit-lb')), 160000);
  assert.equal((await shown('landing-limit-binding')).trim(), 'Limited by the top of the range searched: every weight up to 160,000 lb fits.');
  assert.match(await shown('landing-limit-message'), /^Every weight in the range fits: at 160,000 lb the total landing distance is [\d,.]+ ft/);

  // Nothing fits a short runway.
  await h.page.locator('#w-runway_length_available_ft').fill('1000');
  await run();
  assert.equal(await h.page.getByTestId('takeoff-limit').getAttribute('data-status'), 'none_fits');
  assert.equal((await shown('takeoff-limit-lb')).trim(), '—');
  assert.match(await shown('takeoff-limit-message'), /^No weight from 100,000 to 160,000 lb fits: at 100,000 lb the balanced field length is [\d,.]+ ft\.$/);
  assert.match(await shown('takeoff-limit-binding'), /^Nothing fits because of the runway length: even at 100,000 lb the balanced field length exceeds the 1,000 ft available\.$/);

  // An engine-out climb rate to hold at liftoff binds before the runway does.
  await h.page.locator('#w-runway_length_available_ft').fill('3200');
  await h.page.locator('#w-landing_distance_available_ft').fill('1400');
  await h.page.locator('#w-min_climb_rate_fpm').fill('300');
  await run();
  const climb = await post('/v1/takeoff/weight-limit', { ...limitRequest('takeoff', 3200), min_climb_rate_fpm: 300 });
  assert.deepEqual(sentTo('/v1/takeoff/weight-limit').at(-1), { ...limitRequest('takeoff', 3200), min_climb_rate_fpm: 300 });
  assert.equal(climb.json.weight_limit.binding_constraint, 'climb_rate');
  assert.equal(number(await shown('takeoff-limit-lb')), Math.round(climb.json.weight_limit.weight_lb));
  assert.equal((await shown('takeoff-limit-binding')).trim(),
    'Limited by the climb rate: any heavier and the engine-out climb rate at liftoff would be below the 300 ft/min minimum.');
  assert.ok(!('min_climb_rate_fpm' in sentTo('/v1/landing/weight-limit').at(-1)), 'a climb rate is for the takeoff only');

  await h.page.locator('#w-min_climb_rate_fpm').fill('');
  await run();
});

test('the sensitivities shown are the API\'s, with their units and flags', T, async () => {
  await h.page.waitForSelector('[data-testid="sensitivities-card"][data-state="done"]');
  const rows = await h.page.locator('#sens-rows tr:not([hidden]) th').allTextContents();
  assert.deepEqual(rows.map((r) => r.trim()), ['Weight (ft per 1,000 lb)', 'Runway altitude (ft per 1,000 ft)', 'Temperature (ft per °F)', 'Headwind (ft per kt)']);
  const fields = { weight: 'ft_per_1000_lb', runway_altitude: 'ft_per_1000_ft', temperature: 'ft_per_deg_F', headwind: 'ft_per_kt' };
  for (const phase of ['takeoff', 'landing']) {
    const request = { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE[`${phase}_rules`], accuracy: FAITHFUL };
    assert.deepEqual(sentTo(`/v1/${phase}/sensitivities`).at(-1), request);
    const api = await post(`/v1/${phase}/sensitivities`, request);
    assert.equal(api.status, 200, JSON.stringify(api.json));
    for (const [key, field] of Object.entries(fields)) {
      const s = api.json.sensitivities[key];
      const value = (await shown(`sens-${phase}-${key}`)).trim();
      if (s[field] === null) assert.equal(value, '—', `${phase} ${key}`);
      else assert.equal(number(value), Number(s[field].toFixed(2)), `${phase} ${key}`);
      const cell = h.page.locator(`#sens-${phase}-${key}-cell`);
      assert.match(await cell.textContent(), new RegExp(`${s.scheme} difference`));
      const flag = (await cell.getByTestId('sens-flag').textContent()).trim();
      if (!s.valid) assert.match(flag, /^not valid/, `${phase} ${key}`);
      else if (s.spans_jump) assert.match(flag, /^spans a jump/, `${phase} ${key}`);
      else assert.equal(flag, '', `${phase} ${key}`);
      if (flag) assert.ok(await cell.getByTestId('sens-flag').isVisible());
    }
    // The weight's is the one the planner reads first: it must be there.
    assert.equal(typeof api.json.sensitivities.weight.ft_per_1000_lb, 'number');
  }
});

// The sweep's /v1/charts request for all its altitudes, as the page builds it.
function chartsRequest(atmospheres = [{ day: 'hot' }], accuracy = FAITHFUL) {
  return {
    aircraft_id: SAMPLE.aircraft_id,
    weights_lb: [110000, 115000, 120000, 125000, 130000, 135000, 140000, 145000, 150000],
    runway_altitudes_ft: [0, 2500, 5000],
    atmospheres,
    takeoff_rules: SAMPLE.takeoff_rules,
    landing_rules: SAMPLE.landing_rules,
    accuracy,
    runway_length_available_ft: 3200,
    landing_distance_available_ft: 1400,
    min_weight_lb: 100000,
    max_weight_lb: 160000,
  };
}

test('the field-limited weight against altitude chart is drawn with data, and each chart downloads its CSV', T, async () => {
  await h.page.waitForSelector('[data-testid="altitude-chart"][data-state="done"]');
  assert.deepEqual(sentTo('/v1/charts').at(-1), { ...chartsRequest(), runway_altitudes_ft: [5000] }, 'one request per altitude');
  const lines = await chartSeries('altitude-chart');
  assert.deepEqual(lines, [{ series: 'Takeoff weight limit, hot day (lb)', points: 3 }, { series: 'Landing weight limit, hot day (lb)', points: 3 }]);
  const charts = await post('/v1/charts', chartsRequest());
  assert.equal(charts.status, 200, JSON.stringify(charts.json));
  const table = await chartTable('altitude-chart');
  for (const curve of charts.json.curves)
    ['takeoff', 'landing'].forEach((phase, i) => {
      const w = curve[`${phase}_weight_limit`].weight_lb;
      const row = table.rows.find((r) => r[0] === lbText(curve.runway_altitude_ft));
      assert.equal(row?.[i + 1], lbText(w), `${phase} at ${curve.runway_altitude_ft} ft: ${JSON.stringify(table.rows)}`);
    });

  for (const [button, query, header, rows, file] of [
    ['weight-chart-csv', '?format=csv', 'runway_altitude_ft,day,temperature_F,weight_lb,takeoff_status,balanced_field_length_ft,v1_kt,vr_kt,vlof_kt,landing_status,total_landing_distance_ft,approach_speed_kt', 27, 'milstol-chart.csv'],
    ['altitude-chart-csv', '?format=csv&table=weight-limits', 'runway_altitude_ft,day,temperature_F,takeoff_limit_status,takeoff_weight_lb,takeoff_binding_constraint,landing_limit_status,landing_weight_lb,landing_binding_constraint', 3, 'milstol-weight-limits.csv'],
  ]) {
    const [download, response] = await Promise.all([
      h.page.waitForEvent('download'),
      h.page.waitForResponse((r) => r.url().endsWith(`/v1/charts${query}`)),
      h.page.getByTestId(button).click(),
    ]);
    assert.equal(response.status(), 200);
    assert.match(response.headers()['content-type'], /^text\/csv/);
    const text = await response.text();
    const csv = text.split('\r\n').filter(Boolean);
    assert.equal(csv[0], header);
    assert.equal(csv.length, 1 + rows, text);
    assert.deepEqual(JSON.parse(h.posted.at(-1).body), chartsRequest(), 'the CSV is of the whole sweep');
    assert.equal(download.suggestedFilename(), file);
    assert.equal(readFileSync(await download.path(), 'utf8'), text);
  }
});

test('several atmospheres: one curve per altitude and atmosphere in both charts', T, async () => {
  await h.page.locator('#s-atmospheres').fill('hot, standard, 95 °F');
  await run();
  const atmospheres = [{ day: 'hot' }, { day: 'standard' }, { day: 'temperature', temperature_F: 95 }];
  assert.deepEqual(sentTo('/v1/charts').at(-1).atmospheres, atmospheres);
  const weight = await chartSeries('weight-chart');
  assert.equal(weight.length, 18, 'three altitudes x three atmospheres, in two panels');
  assert.ok(weight.some((s) => s.series === 'Balanced field, 2,500 ft, 95 °F (ft)' && s.points === 9), JSON.stringify(weight));
  const altitude = await chartSeries('altitude-chart');
  assert.deepEqual(altitude.map((s) => s.series).sort(), ['Landing weight limit, 95 °F (lb)', 'Landing weight limit, hot day (lb)', 'Landing weight limit, standard day (lb)',
    'Takeoff weight limit, 95 °F (lb)', 'Takeoff weight limit, hot day (lb)', 'Takeoff weight limit, standard day (lb)']);
  for (const s of altitude) assert.equal(s.points, 3, JSON.stringify(altitude));
  await h.page.locator('#s-atmospheres').fill('');
  await run();
});

test('converged accuracy goes with every request, and the summary shows the converged answer', T, async () => {
  const from = h.posted.length;
  await h.page.locator('#a-mode').selectOption('converged');
  assert.ok(await h.page.locator('#a-tolerance').isVisible());
  await run();
  const converged = { mode: 'converged' };
  const sent = h.posted.slice(from);
  assert.ok(sent.length >= 7, sent.map((p) => p.path).join(' '));
  for (const p of sent) assert.deepEqual(JSON.parse(p.body).accuracy, converged, p.path);

  const takeoff = await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.takeoff_rules, accuracy: converged });
  assert.equal(takeoff.status, 200);
  assert.deepEqual(takeoff.json.accuracy, { mode: 'converged', tolerance: 1e-8 });
  const t = takeoff.json.result;
  assert.equal(number(await shown('balanced-field-ft')), Number(t.balanced_field_length_ft.toFixed(1)));
  assert.equal(number(await shown('v1-kt')), Number(t.v1_kt.toFixed(2)));
  assert.equal(await h.page.getByTestId('takeoff-accuracy').getAttribute('data-mode'), 'converged');
  assert.equal((await shown('takeoff-accuracy')).trim(), 'converged, tolerance 1e-8');
  assert.equal(await h.page.getByTestId('landing-accuracy').getAttribute('data-mode'), 'converged');
  const landing = await post('/v1/landing', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.landing_rules, accuracy: converged });
  assert.equal(number(await shown('landing-total-ft')), Number(landing.json.result.total_distance_ft.toFixed(1)));
  const limit = await post('/v1/takeoff/weight-limit', limitRequest('takeoff', 3200, converged));
  assert.equal(number(await shown('takeoff-limit-lb')), Math.round(limit.json.weight_limit.weight_lb));
  assert.equal(await h.page.getByTestId('limit-accuracy').getAttribute('data-mode'), 'converged');
  assert.match(await h.page.locator('#sweep-note').textContent(), /Accuracy: converged, tolerance 1e-8\./);

  await h.page.locator('#a-mode').selectOption('faithful');
  assert.ok(!(await h.page.locator('#a-tolerance').isVisible()));
  await run();
  assert.equal((await shown('takeoff-accuracy')).trim(), 'faithful 1973');
  assert.equal(number(await shown('v1-kt')), 82.49);
});

test('a problem from the analyses names the field it is about, in words', T, async () => {
  await h.page.locator('#w-runway_length_available_ft').fill('-100');
  await run();
  const problem = h.page.locator('[data-testid="problem"][data-kinds~="takeoff-weight-limit"]');
  await problem.waitFor();
  const api = await post('/v1/takeoff/weight-limit', limitRequest('takeoff', -100));
  assert.equal(api.status, 422);
  assert.equal(api.json.pointer, '/runway_length_available_ft');
  // The server's own text stays, folded under "Technical details"; the person reads words.
  assert.equal((await problem.getByTestId('problem-detail').textContent()).trim(), api.json.detail);
  assert.match(await problem.locator('.problem-head').textContent(), /^([A-Za-z ]+ and )?takeoff weight limit( and [a-z ]+)?: check Runway length available \(ft\)$/i);
  const words = (await problem.getByTestId('problem-words').textContent()).trim();
  assert.match(words, /^Runway length available \(ft\) must be /);
  const visible = await problem.innerText();
  for (const code of ['urn:milstol', '422', '/runway_length_available_ft']) assert.ok(!visible.includes(code), `"${code}" shown in ${visible}`);
  const input = h.page.locator('#w-runway_length_available_ft');
  assert.equal(await input.getAttribute('aria-invalid'), 'true');
  assert.equal((await h.page.locator('#w-runway_length_available_ft-error').textContent()).trim(), words);
  assert.equal(await h.page.getByTestId('weight-limit-card').getAttribute('data-state'), 'error');
  // The landing's limit still answered.
  assert.equal(await h.page.getByTestId('landing-limit').getAttribute('data-status'), 'found');
  await input.fill('3200');
  await run();
  assert.equal(await h.page.locator('[data-testid="problem"]').count(), 0);
});

test('an uploaded JSON aircraft and an original deck become selectable aircraft', T, async () => {
  await h.page.locator('#aircraft-file').setInputFiles(path.join(repo, 'docs/examples/sample-aircraft.json'));
  await h.page.waitForFunction(() => /stored as/.test(document.getElementById('aircraft-note').textContent));
  const uploaded = await h.page.locator('#aircraft').inputValue();
  assert.notEqual(uploaded, 'milstol-1973-sample');
  const stored = await fetch(`${h.base}/v1/aircraft/${uploaded}`);
  assert.equal(stored.status, 200);

  await h.page.locator('#deck-file').setInputFiles(path.join(repo, 'tests/data/sample-deck.txt'));
  await h.page.getByTestId('deck-results').waitFor();
  const runs = h.page.getByTestId('deck-run');
  assert.equal(await runs.count(), 2);
  assert.match(await h.page.getByTestId('deck-results').textContent(), /82\.49/);
  await runs.first().getByTestId('use-deck-aircraft').click();
  const deckAircraft = await h.page.locator('#aircraft').inputValue();
  assert.match(deckAircraft, /^[0-9a-f]{16,}$/);
  await run();
  assert.equal(number(await shown('v1-kt')), 82.49);
  // The takeoff run's aircraft is for the takeoff: the landing keeps the aircraft it had.
  assert.equal(sentTo('/v1/takeoff').at(-1).aircraft_id, deckAircraft);
  assert.equal(sentTo('/v1/landing').at(-1).aircraft_id, uploaded);

  // A broken deck shows the reader's complaint and its line, in words.
  await h.page.locator('#deck-file').setInputFiles({ name: 'bad.txt', mimeType: 'text/plain', buffer: Buffer.from('$MAIN NOSUCH=1 $\n') });
  const problem = h.page.locator('[data-testid="problem"][data-kinds~="deck"]');
  await problem.waitFor();
  assert.match(await problem.getByTestId('problem-words').textContent(), /^The deck file could not be read: line 1/);
  await h.page.locator('#aircraft').selectOption('milstol-1973-sample');
  await h.page.locator('#landing-aircraft').selectOption('');
});

stateTests();
chartTests();
toldTests();
linkTests();
runwayTests();
phoneTests();
accessibilityTests();

test('the pages raised no script errors', T, () => {
  assert.deepEqual(h.pageErrors, []);
});
