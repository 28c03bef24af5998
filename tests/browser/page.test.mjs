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
const takeoffBodies = [];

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
    if (r.method() === 'POST' && new URL(r.url()).pathname === '/v1/takeoff') takeoffBodies.push(r.postData());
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
  const sent = JSON.parse(takeoffBodies.at(-1));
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
