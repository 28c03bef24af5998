// Browser test of the mission planner page: the real milstol-server binary,
// Debian's Chromium driven by playwright-core, and the API asked directly
// (node's fetch) for the answers the page must show.
//
//   MILSTOL_SERVER_BINARY=build/server/milstol-server node --test page.test.mjs
//   node page.test.mjs build/server/milstol-server
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '..', '..');
const argBinary = process.argv.slice(2).find((a) => !a.startsWith('-') && !a.endsWith('.mjs'));
// A path given is taken from the current folder; the default from the repository root.
const given = argBinary || process.env.MILSTOL_SERVER_BINARY;
const binary = given ? path.resolve(given) : path.join(repo, 'build/server/milstol-server');
const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
const screenshot = path.join(repo, 'artifacts', 'page.png');

const SAMPLE = {
  aircraft_id: 'milstol-1973-sample',
  conditions: { weight_lb: 135000, runway_altitude_ft: 2500, atmosphere: { day: 'hot' } },
  takeoff_rules: { vmcg_kt: 65, vmca_kt: 85, flap_deg: 25 },
  landing_rules: { flap_deg: 50, max_sink_rate_fps: 12 },
};

const T = { timeout: 90000 };
let server;
let base;
let context;
let page;
let userDataDir;
const pageErrors = [];
// Every POST the page sent to the API, in order: {path (with the query), body}.
const posted = [];
const sentTo = (route) => posted.filter((p) => p.path === route).map((p) => JSON.parse(p.body));

function startServer() {
  return new Promise((resolve, reject) => {
    if (!existsSync(binary)) return reject(new Error(`server binary not found: ${binary} (build it, or pass its path)`));
    const child = spawn(binary, ['--host', '127.0.0.1', '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    server = child; // stopped in after(), whatever happens here
    let out = '';
    let err = '';
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      reject(new Error(`server did not start in 15 s\nstdout: ${out}\nstderr: ${err}`));
    }, 15000);
    child.stdout.on('data', (chunk) => {
      out += chunk;
      for (const line of out.split('\n')) {
        if (!line.includes('"listening"')) continue;
        try {
          const event = JSON.parse(line);
          clearTimeout(timer);
          child.stdout.removeAllListeners('data');
          child.stdout.resume(); // keep draining the request log
          resolve({ child, port: event.port });
          return;
        } catch {
          /* a partial line: wait for more */
        }
      }
    });
    child.stderr.on('data', (chunk) => (err += chunk));
    child.on('exit', (code) => {
      clearTimeout(timer);
      reject(new Error(`server exited with ${code} before listening\nstdout: ${out}\nstderr: ${err}`));
    });
  });
}

async function post(route, body) {
  const res = await fetch(`${base}${route}`, {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify(body),
  });
  return { status: res.status, type: res.headers.get('content-type'), json: await res.json() };
}

// Runs the form as it stands and waits for every request of the run to be answered.
async function run() {
  await page.getByTestId('run').click();
  await page.waitForSelector('body[data-state="done"]');
}

const number = (text) => Number(text.replace(/[,\s]/g, '').replace('−', '-'));
const shown = (testid) => page.getByTestId(testid).first().textContent();

before(async () => {
  const started = await startServer();
  base = `http://127.0.0.1:${started.port}`;
  assert.ok(existsSync(chromiumPath), `${chromiumPath} is missing: apt-get install -y chromium`);
  userDataDir = mkdtempSync(path.join(tmpdir(), 'milstol-chromium-'));
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: chromiumPath,
    headless: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1440, height: 1000 },
    deviceScaleFactor: 1,
  });
  page = context.pages()[0] || (await context.newPage());
  page.setDefaultTimeout(20000);
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  // The browser logs each 4xx answer as a failed resource: those are the error tests' own.
  page.on('console', (m) => {
    if (m.type() === 'error' && !/Failed to load resource: the server responded with a status of 4\d\d/.test(m.text()))
      pageErrors.push(`console: ${m.text()}`);
  });
  page.on('request', (r) => {
    const url = new URL(r.url());
    if (r.method() === 'POST' && url.pathname.startsWith('/v1/')) posted.push({ path: url.pathname + url.search, body: r.postData() });
  });
  await page.goto(base + '/');
  await page.waitForSelector('body[data-ready="true"]');
}, { timeout: 60000 });

after(async () => {
  if (context) await context.close().catch(() => {});
  if (server && server.exitCode === null) {
    const stopped = new Promise((resolve) => server.once('exit', resolve));
    server.kill('SIGTERM');
    await Promise.race([stopped, new Promise((r) => setTimeout(r, 5000))]);
    if (server.exitCode === null) server.kill('SIGKILL');
  }
  if (userDataDir) rmSync(userDataDir, { recursive: true, force: true });
}, { timeout: 30000 });

test('the page loads from the server with the built-in aircraft and the sample rules prefilled', T, async () => {
  assert.match(await page.title(), /MILSTOL/);
  assert.equal(await page.locator('#aircraft').inputValue(), 'milstol-1973-sample');
  assert.equal(await page.locator('#t-vmcg_kt').inputValue(), '65');
  assert.equal(await page.locator('#t-vmca_kt').inputValue(), '85');
  assert.equal(await page.locator('#t-flap_deg').inputValue(), '25');
  assert.equal(await page.locator('#l-flap_deg').inputValue(), '50');
  assert.equal(await page.locator('#l-max_sink_rate_fps').inputValue(), '12');
  assert.equal(await page.locator('#t-rotation_rate_dps').getAttribute('placeholder'), '8', 'listing default shown');
});

test('the sample case shows the API answer for the same request', T, async () => {
  await page.getByTestId('sample-case').click();
  await page.waitForSelector('body[data-state="done"]');
  await page.waitForSelector('[data-testid="weight-chart"][data-state="done"]');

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
  assert.equal(await page.getByTestId('takeoff-status').getAttribute('data-status'), t.status);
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

// The points of each plotted path, from its "d" attribute.
async function plotted(testid) {
  return page.getByTestId(testid).locator('svg path.series').evaluateAll((paths) =>
    paths.map((p) => ({ series: p.dataset.series, points: (p.getAttribute('d').match(/[ML]/g) || []).length })));
}

test('the takeoff history, landing history and weight charts are drawn with data', T, async () => {
  const takeoff = await plotted('takeoff-history-chart');
  assert.ok(takeoff.length >= 8, `takeoff chart paths: ${JSON.stringify(takeoff)}`);
  for (const name of ['All engines', 'Continued', 'Aborted'])
    assert.ok(takeoff.some((s) => s.series === name && s.points >= 10), `series ${name} has points: ${JSON.stringify(takeoff)}`);
  const labels = await page.getByTestId('takeoff-history-chart').locator('svg text.event-label').allTextContents();
  for (const e of ['Engine failure V1', 'Rotation VR', 'Liftoff VLOF']) assert.ok(labels.some((l) => l.startsWith(e)), `event ${e} in ${labels}`);

  const landing = await plotted('landing-history-chart');
  assert.ok(landing.some((s) => s.series === 'Ground' && s.points >= 10), JSON.stringify(landing));
  const landingLabels = await page.getByTestId('landing-history-chart').locator('svg text.event-label').allTextContents();
  assert.ok(landingLabels.some((l) => l.startsWith('Touchdown')) && landingLabels.some((l) => l.startsWith('Nosedown')));

  const weight = await plotted('weight-chart');
  assert.equal(weight.length, 6, 'three altitudes in two panels');
  for (const s of weight) assert.equal(s.points, 9, `nine weights from 110,000 to 150,000 lb: ${JSON.stringify(weight)}`);
  assert.equal(await page.getByTestId('weight-chart').locator('svg circle.point').count(), 54);
  assert.equal((await shown('sweep-progress')).trim(), '3 of 3 altitudes');

  // The chart's point for 135,000 lb at 2,500 ft is the matrix answer.
  const m = await post('/v1/performance/matrix', {
    aircraft_id: SAMPLE.aircraft_id, weights_lb: [135000], runway_altitudes_ft: [2500], atmospheres: [{ day: 'hot' }],
    takeoff_rules: SAMPLE.takeoff_rules, landing_rules: SAMPLE.landing_rules,
  });
  assert.equal(m.status, 200);
  const tips = await page.getByTestId('weight-chart').locator('svg circle.point title').allTextContents();
  const bfl = Math.round(m.json.cases[0].takeoff.balanced_field_length_ft).toLocaleString('en-US');
  assert.ok(tips.some((t) => t.startsWith('2,500 ft:') && t.includes('135,000') && t.includes(bfl)), `no point with ${bfl} ft in ${tips.slice(0, 3)}`);

  mkdirSync(path.dirname(screenshot), { recursive: true });
  await page.screenshot({ path: screenshot, fullPage: true });
  assert.ok(readFileSync(screenshot).length > 10000);
});

// The sample's weight-limit query as the page sends it: the conditions without the weight.
const SITE = { runway_altitude_ft: 2500, atmosphere: { day: 'hot' } };
const FAITHFUL = { mode: 'faithful' };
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
  await page.waitForSelector('[data-testid="weight-limit-card"][data-state="done"]');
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
    const shownWeight = page.getByTestId(`${phase}-limit-lb`);
    assert.equal(number(await shownWeight.textContent()), Math.round(w.weight_lb));
    assert.equal(Number(await shownWeight.getAttribute('data-value')), w.weight_lb);
    const binding = page.getByTestId(`${phase}-limit-binding`);
    assert.equal((await binding.textContent()).trim(), words);
    assert.equal(await binding.getAttribute('data-binding'), 'field_length');
    assert.match(await shown(`${phase}-limit-margin`), new RegExp(`margin ${ftText(w.margin_ft).replace('.', '\\.')} ft`));
    assert.equal((await shown(`${phase}-limit-message`)).trim(), '');
  }
  assert.equal(await page.getByTestId('limit-accuracy').getAttribute('data-mode'), 'faithful');

  // A runway where the balanced field jumps past it, and a landing distance the whole range fits.
  await page.locator('#w-runway_length_available_ft').fill('3000');
  await page.locator('#w-landing_distance_available_ft').fill('2500');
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
  assert.equal(await page.getByTestId('landing-limit').getAttribute('data-status'), 'max_weight_fits');
  assert.equal(number(await shown('landing-limit-lb')), 160000);
  assert.equal((await shown('landing-limit-binding')).trim(), 'Limited by the top of the range searched: every weight up to 160,000 lb fits.');
  assert.match(await shown('landing-limit-message'), /^Every weight in the range fits: at 160,000 lb the total landing distance is [\d,.]+ ft/);

  // Nothing fits a short runway.
  await page.locator('#w-runway_length_available_ft').fill('1000');
  await run();
  assert.equal(await page.getByTestId('takeoff-limit').getAttribute('data-status'), 'none_fits');
  assert.equal((await shown('takeoff-limit-lb')).trim(), '—');
  assert.match(await shown('takeoff-limit-message'), /^No weight from 100,000 to 160,000 lb fits: at 100,000 lb the balanced field length is [\d,.]+ ft\.$/);
  assert.match(await shown('takeoff-limit-binding'), /^Nothing fits because of the runway length: even at 100,000 lb the balanced field length exceeds the 1,000 ft available\.$/);

  // An engine-out climb rate to hold at liftoff binds before the runway does.
  await page.locator('#w-runway_length_available_ft').fill('3200');
  await page.locator('#w-landing_distance_available_ft').fill('1400');
  await page.locator('#w-min_climb_rate_fpm').fill('300');
  await run();
  const climb = await post('/v1/takeoff/weight-limit', { ...limitRequest('takeoff', 3200), min_climb_rate_fpm: 300 });
  assert.deepEqual(sentTo('/v1/takeoff/weight-limit').at(-1), { ...limitRequest('takeoff', 3200), min_climb_rate_fpm: 300 });
  assert.equal(climb.json.weight_limit.binding_constraint, 'climb_rate');
  assert.equal(number(await shown('takeoff-limit-lb')), Math.round(climb.json.weight_limit.weight_lb));
  assert.equal((await shown('takeoff-limit-binding')).trim(),
    'Limited by the climb rate: any heavier and the engine-out climb rate at liftoff would be below the 300 ft/min minimum.');
  assert.ok(!('min_climb_rate_fpm' in sentTo('/v1/landing/weight-limit').at(-1)), 'a climb rate is for the takeoff only');

  await page.locator('#w-min_climb_rate_fpm').fill('');
  await run();
});

test('the sensitivities shown are the API\'s, with their units and flags', T, async () => {
  await page.waitForSelector('[data-testid="sensitivities-card"][data-state="done"]');
  const rows = await page.locator('#sens-rows th').allTextContents();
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
      const cell = page.locator(`#sens-${phase}-${key}-cell`);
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
  await page.waitForSelector('[data-testid="altitude-chart"][data-state="done"]');
  assert.deepEqual(sentTo('/v1/charts').at(-1), { ...chartsRequest(), runway_altitudes_ft: [5000] }, 'one request per altitude');
  const lines = await plotted('altitude-chart');
  assert.deepEqual(lines, [{ series: 'Takeoff, hot day', points: 3 }, { series: 'Landing, hot day', points: 3 }]);
  assert.equal(await page.getByTestId('altitude-chart').locator('svg circle.point').count(), 6);
  const charts = await post('/v1/charts', chartsRequest());
  assert.equal(charts.status, 200, JSON.stringify(charts.json));
  const tips = await page.getByTestId('altitude-chart').locator('svg circle.point title').allTextContents();
  for (const curve of charts.json.curves)
    for (const phase of ['takeoff', 'landing']) {
      const w = curve[`${phase}_weight_limit`].weight_lb;
      const label = `${phase === 'takeoff' ? 'Takeoff' : 'Landing'}, hot day: Runway altitude ${lbText(curve.runway_altitude_ft)}`;
      assert.ok(tips.includes(`${label}, ${phase === 'takeoff' ? 'Takeoff' : 'Landing'} weight limit ${lbText(w)}`), `${label} ${lbText(w)} in ${tips}`);
    }

  for (const [button, query, header, rows, file] of [
    ['weight-chart-csv', '?format=csv', 'runway_altitude_ft,day,temperature_F,weight_lb,takeoff_status,balanced_field_length_ft,v1_kt,vr_kt,vlof_kt,landing_status,total_landing_distance_ft,approach_speed_kt', 27, 'milstol-chart.csv'],
    ['altitude-chart-csv', '?format=csv&table=weight-limits', 'runway_altitude_ft,day,temperature_F,takeoff_limit_status,takeoff_weight_lb,takeoff_binding_constraint,landing_limit_status,landing_weight_lb,landing_binding_constraint', 3, 'milstol-weight-limits.csv'],
  ]) {
    const [download, response] = await Promise.all([
      page.waitForEvent('download'),
      page.waitForResponse((r) => r.url().endsWith(`/v1/charts${query}`)),
      page.getByTestId(button).click(),
    ]);
    assert.equal(response.status(), 200);
    assert.match(response.headers()['content-type'], /^text\/csv/);
    const text = await response.text();
    const csv = text.split('\r\n').filter(Boolean);
    assert.equal(csv[0], header);
    assert.equal(csv.length, 1 + rows, text);
    assert.deepEqual(JSON.parse(posted.at(-1).body), chartsRequest(), 'the CSV is of the whole sweep');
    assert.equal(download.suggestedFilename(), file);
    assert.equal(readFileSync(await download.path(), 'utf8'), text);
  }
});

test('several atmospheres: one curve per altitude and atmosphere in both charts', T, async () => {
  await page.locator('#s-atmospheres').fill('hot, standard, 95 °F');
  await run();
  const atmospheres = [{ day: 'hot' }, { day: 'standard' }, { day: 'temperature', temperature_F: 95 }];
  assert.deepEqual(sentTo('/v1/charts').at(-1).atmospheres, atmospheres);
  const weight = await plotted('weight-chart');
  assert.equal(weight.length, 18, 'three altitudes x three atmospheres, in two panels');
  assert.ok(weight.some((s) => s.series === '2,500 ft, 95 °F' && s.points === 9), JSON.stringify(weight));
  const altitude = await plotted('altitude-chart');
  assert.deepEqual(altitude.map((s) => s.series).sort(), ['Landing, 95 °F', 'Landing, hot day', 'Landing, standard day', 'Takeoff, 95 °F', 'Takeoff, hot day', 'Takeoff, standard day']);
  for (const s of altitude) assert.equal(s.points, 3, JSON.stringify(altitude));
  await page.locator('#s-atmospheres').fill('');
  await run();
});

test('converged accuracy goes with every request, and the summary shows the converged answer', T, async () => {
  const from = posted.length;
  await page.locator('#a-mode').selectOption('converged');
  assert.ok(await page.locator('#a-tolerance').isVisible());
  await run();
  const converged = { mode: 'converged' };
  const sent = posted.slice(from);
  assert.ok(sent.length >= 7, sent.map((p) => p.path).join(' '));
  for (const p of sent) assert.deepEqual(JSON.parse(p.body).accuracy, converged, p.path);

  const takeoff = await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.takeoff_rules, accuracy: converged });
  assert.equal(takeoff.status, 200);
  assert.deepEqual(takeoff.json.accuracy, { mode: 'converged', tolerance: 1e-8 });
  const t = takeoff.json.result;
  assert.equal(number(await shown('balanced-field-ft')), Number(t.balanced_field_length_ft.toFixed(1)));
  assert.equal(number(await shown('v1-kt')), Number(t.v1_kt.toFixed(2)));
  assert.equal(await page.getByTestId('takeoff-accuracy').getAttribute('data-mode'), 'converged');
  assert.equal((await shown('takeoff-accuracy')).trim(), 'converged, tolerance 1e-8');
  assert.equal(await page.getByTestId('landing-accuracy').getAttribute('data-mode'), 'converged');
  const landing = await post('/v1/landing', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.landing_rules, accuracy: converged });
  assert.equal(number(await shown('landing-total-ft')), Number(landing.json.result.total_distance_ft.toFixed(1)));
  const limit = await post('/v1/takeoff/weight-limit', limitRequest('takeoff', 3200, converged));
  assert.equal(number(await shown('takeoff-limit-lb')), Math.round(limit.json.weight_limit.weight_lb));
  assert.equal(await page.getByTestId('limit-accuracy').getAttribute('data-mode'), 'converged');
  assert.match(await page.locator('#sweep-note').textContent(), /Accuracy: converged, tolerance 1e-8\./);

  await page.locator('#a-mode').selectOption('faithful');
  assert.ok(!(await page.locator('#a-tolerance').isVisible()));
  await run();
  assert.equal((await shown('takeoff-accuracy')).trim(), 'faithful 1973');
  assert.equal(number(await shown('v1-kt')), 82.49);
});

test('a problem from the analyses names the field it is about', T, async () => {
  await page.locator('#w-runway_length_available_ft').fill('-100');
  await run();
  const problem = page.locator('[data-testid="problem"][data-kinds~="takeoff-weight-limit"]');
  await problem.waitFor();
  const api = await post('/v1/takeoff/weight-limit', limitRequest('takeoff', -100));
  assert.equal(api.status, 422);
  assert.equal(api.json.pointer, '/runway_length_available_ft');
  assert.equal((await problem.getByTestId('problem-detail').textContent()).trim(), api.json.detail);
  assert.match(await problem.textContent(), /^([A-Za-z ]+ and )?takeoff weight limit( and [a-z ]+)?: 422 /i);
  assert.match(await problem.textContent(), /field: Runway length available \(ft\)/);
  const input = page.locator('#w-runway_length_available_ft');
  assert.equal(await input.getAttribute('aria-invalid'), 'true');
  assert.equal((await page.locator('#w-runway_length_available_ft-error').textContent()).trim(), api.json.detail);
  assert.equal(await page.getByTestId('weight-limit-card').getAttribute('data-state'), 'error');
  // The landing's limit still answered.
  assert.equal(await page.getByTestId('landing-limit').getAttribute('data-status'), 'found');
  await input.fill('3200');

  // A converged tolerance out of range: every request refuses it, shown once.
  await page.locator('#a-mode').selectOption('converged');
  await page.locator('#a-tolerance').fill('0.5');
  await run();
  const tolerance = page.locator('[data-testid="problem"][data-kinds~="takeoff"]');
  await tolerance.waitFor();
  const refused = await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.takeoff_rules, accuracy: { mode: 'converged', tolerance: 0.5 } });
  assert.equal(refused.status, 422);
  assert.equal(refused.json.pointer, '/accuracy/tolerance');
  assert.equal(await page.locator('[data-testid="problem"]').count(), 1);
  assert.equal(await tolerance.getAttribute('data-kinds'), 'takeoff landing');
  assert.equal((await tolerance.getByTestId('problem-detail').textContent()).trim(), refused.json.detail);
  assert.match(await tolerance.textContent(), /field: Tolerance/);
  assert.equal(await page.locator('#a-tolerance').getAttribute('aria-invalid'), 'true');
  assert.equal(await page.getByTestId('weight-limit-card').getAttribute('data-state'), 'skipped');
  await page.locator('#a-tolerance').fill('');
  await page.locator('#a-mode').selectOption('faithful');
  await run();
  assert.equal(await page.locator('[data-testid="problem"]').count(), 0);
});

test('a negative weight shows the server\'s problem detail on the weight input', T, async () => {
  await page.locator('#c-weight_lb').fill('-1000');
  await page.getByTestId('run').click();
  const problem = page.locator('[data-testid="problem"][data-kinds~="takeoff"]');
  await problem.waitFor();
  const api = await post('/v1/takeoff', {
    aircraft_id: SAMPLE.aircraft_id,
    conditions: { ...SAMPLE.conditions, weight_lb: -1000 },
    rules: SAMPLE.takeoff_rules,
  });
  assert.equal(api.status, 422);
  assert.equal(api.json.pointer, '/conditions/weight_lb');
  assert.equal((await problem.getByTestId('problem-detail').textContent()).trim(), api.json.detail);
  assert.match(await problem.textContent(), /422/);
  const weight = page.locator('#c-weight_lb');
  assert.equal(await weight.getAttribute('aria-invalid'), 'true');
  assert.match(await weight.getAttribute('class'), /invalid/);
  assert.equal((await page.locator('#c-weight_lb-error').textContent()).trim(), api.json.detail);
  assert.equal(await page.getByTestId('takeoff-status').getAttribute('data-status'), 'error');
  // Fixing it clears the error.
  await page.locator('#c-weight_lb').fill('135000');
  await page.getByTestId('run').click();
  await page.waitForSelector('body[data-state="done"]');
  await page.waitForSelector('[data-testid="weight-chart"][data-state="done"]');
  assert.equal(await page.locator('[data-testid="problem"]').count(), 0);
  assert.equal(number(await shown('v1-kt')), 82.49);
});

test('an uploaded JSON aircraft and an original deck become selectable aircraft', T, async () => {
  await page.locator('#aircraft-file').setInputFiles(path.join(repo, 'docs/examples/sample-aircraft.json'));
  await page.waitForFunction(() => /stored as/.test(document.getElementById('aircraft-note').textContent));
  const uploaded = await page.locator('#aircraft').inputValue();
  assert.notEqual(uploaded, 'milstol-1973-sample');
  const stored = await fetch(`${base}/v1/aircraft/${uploaded}`);
  assert.equal(stored.status, 200);

  await page.locator('#deck-file').setInputFiles(path.join(repo, 'tests/data/sample-deck.txt'));
  await page.getByTestId('deck-results').waitFor();
  const runs = page.getByTestId('deck-run');
  assert.equal(await runs.count(), 2);
  assert.match(await page.getByTestId('deck-results').textContent(), /82\.49/);
  await runs.first().getByTestId('use-deck-aircraft').click();
  const deckAircraft = await page.locator('#aircraft').inputValue();
  assert.match(deckAircraft, /^[0-9a-f]{16,}$/);
  await page.getByTestId('run').click();
  await page.waitForSelector('body[data-state="done"]');
  assert.equal(number(await shown('v1-kt')), 82.49);

  // A broken deck shows the reader's complaint and its line.
  await page.locator('#deck-file').setInputFiles({ name: 'bad.txt', mimeType: 'text/plain', buffer: Buffer.from('$MAIN NOSUCH=1 $\n') });
  const problem = page.locator('[data-testid="problem"][data-kinds~="deck"]');
  await problem.waitFor();
  assert.match(await problem.textContent(), /line 1/);
});

test('the page raised no script errors', T, () => {
  assert.deepEqual(pageErrors, []);
});
