// The page's states: busy always clears, a failed case shows no figure,
// inputs checked as typed with the server's rules, stale figures marked, the
// deck's own landing aircraft, problems in view and in words, the engine-out
// climb said loudly.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { h, SAMPLE, T, repo, post, run, sample, sentTo, number, shown, ensureSample } from './harness.mjs';

// Back to faithful accuracy with no tolerance, and a clean run of the sample.
async function faithfulSample() {
  await h.page.locator('#a-tolerance').fill('');
  await h.page.locator('#a-mode').selectOption('faithful');
  await sample();
  assert.equal(await h.page.locator('[data-testid="problem"]').count(), 0);
}

const schemaField = async (list, name) => (await (await fetch(`${h.base}/v1/schema/fields`)).json())[list].find((f) => f.name === name);

export function stateTests() {
  test('busy always clears: a tolerance that is not a number, typed while a run is in flight, then Sample case', T, async () => {
    const page = h.page;
    await ensureSample();
    let release;
    const held = new Promise((resolve) => (release = resolve));
    await page.route('**/v1/charts', async (route) => {
      await held; // the first run's sweep waits here
      await route.continue().catch(() => {});
    });
    try {
      const sweep = page.waitForRequest('**/v1/charts');
      await page.getByTestId('run').click();
      await sweep;
      await page.locator('#a-mode').selectOption('converged');
      await page.locator('#a-tolerance').click();
      await page.keyboard.type('1e-');
      await page.getByTestId('sample-case').click();
      await page.waitForFunction(() => !document.getElementById('run').disabled, null, { timeout: 5000 });
      assert.equal((await shown('run')).trim(), 'Run');
      assert.equal(await page.locator('body').getAttribute('data-state'), 'done');
      assert.match(await page.getByTestId('problem-words').first().textContent(), /^Tolerance is not a number/);
    } finally {
      release();
      await page.unroute('**/v1/charts');
    }
    await faithfulSample();
  });

  test('a failed case shows no figure that could be read as valid, and says why in words', T, async () => {
    const page = h.page;
    await page.locator('#c-weight_lb').fill('400000');
    await run();
    const conditions = { ...SAMPLE.conditions, weight_lb: 400000 };
    const t = (await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions, rules: SAMPLE.takeoff_rules })).json.result;
    const l = (await post('/v1/landing', { aircraft_id: SAMPLE.aircraft_id, conditions, rules: SAMPLE.landing_rules })).json.result;
    assert.equal(t.status, 'integration_limit');
    assert.notEqual(l.status, 'ok');
    for (const id of ['v1-kt', 'vr-kt', 'vlof-kt', 'vstall-kt', 'balanced-field-ft', 'continued-distance-ft', 'aborted-distance-ft',
      'approach-speed-kt', 'landing-stall-kt', 'glide-slope-deg', 'landing-total-ft'])
      assert.equal((await shown(id)).trim(), '—', id);
    // Not one of the figures the run stopped with is on the cards.
    const cards = (await page.getByTestId('takeoff-card').innerText()) + (await page.getByTestId('landing-card').innerText());
    for (const v of [t.v1_kt, t.vr_kt, t.vlof_kt, l.approach_speed_kt]) assert.ok(!cards.includes(v.toFixed(2)), `${v.toFixed(2)} shown`);
    assert.match(await shown('takeoff-why'), /^No valid takeoff: The run reached the program's integration limit/);
    assert.match(await shown('landing-why'), /^No valid landing: No descending approach meets the rules/);
    assert.match(await page.getByTestId('told-takeoff-failed').textContent(), /^NO VALID TAKEOFF/);
    assert.ok(!(await page.getByTestId('told-card').innerText()).includes(String(Math.round(t.vr_kt))), 'no VR on the TOLD card');
    await page.locator('#c-weight_lb').fill('135000');
    await run();
    assert.equal(number(await shown('v1-kt')), 82.49);
    assert.equal((await shown('takeoff-why')).trim(), '');
  });

  test('inputs are checked as typed with the server\'s own rules (GET /v1/schema/fields), and a run refuses them', T, async () => {
    const page = h.page;
    const weight = await schemaField('conditions', 'weight_lb');
    const tolerance = await schemaField('accuracy', 'tolerance');
    await page.locator('#c-weight_lb').fill('-1000');
    // Marked before any run, with the rule the server serves.
    assert.equal(await page.locator('#c-weight_lb').getAttribute('aria-invalid'), 'true');
    assert.equal((await page.locator('#c-weight_lb-error').textContent()).trim(),
      `Gross weight (lb) must be more than ${weight.exclusiveMinimum} lb and at most ${weight.maximum.toLocaleString('en-US')} lb; -1,000 is not.`);
    await page.locator('#a-mode').selectOption('converged');
    await page.locator('#a-tolerance').fill('0.5');
    assert.equal((await page.locator('#a-tolerance-error').textContent()).trim(),
      `Tolerance must be at least ${tolerance.minimum} and at most ${tolerance.maximum}; 0.5 is not.`);
    const before = h.posted.length;
    await run();
    assert.equal(h.posted.length, before, 'nothing is sent');
    assert.equal(await page.locator('[data-testid="problem"][data-kinds="input"]').count(), 2);
    assert.equal(await page.getByTestId('takeoff-status').getAttribute('data-status'), 'not_run');
    assert.equal((await shown('v1-kt')).trim(), '—');
    assert.equal(await page.getByTestId('told-card').getAttribute('data-state'), 'refused');
    // Fixing a field clears its mark as it is typed.
    await page.locator('#c-weight_lb').fill('135000');
    assert.equal(await page.locator('#c-weight_lb').getAttribute('aria-invalid'), null);
    await faithfulSample();
  });

  test('figures are marked stale as soon as an input changes, and current again after a run', T, async () => {
    const page = h.page;
    await sample();
    assert.equal(await page.locator('body').getAttribute('data-stale'), 'false');
    assert.ok(!(await page.getByTestId('stale-banner').isVisible()));
    await page.locator('#c-weight_lb').fill('130000');
    assert.ok(await page.getByTestId('stale-banner').isVisible());
    assert.match(await shown('told-state'), /^STALE/);
    await page.locator('#c-weight_lb').fill('135000'); // back to the inputs the figures are for
    assert.ok(!(await page.getByTestId('stale-banner').isVisible()));
    await page.locator('#c-runway_altitude_ft').fill('0');
    assert.ok(await page.getByTestId('stale-banner').isVisible());
    await run();
    assert.ok(!(await page.getByTestId('stale-banner').isVisible()));
    assert.equal(await shown('told-state'), 'for the inputs shown');
  });

  test('a deck\'s takeoff and landing runs each fly their own aircraft, and the note follows the choice', T, async () => {
    const page = h.page;
    const text = (await import('node:fs')).readFileSync(path.join(repo, 'tests/data/sample-deck.txt'), 'utf8');
    const deck = await (await fetch(`${h.base}/v1/decks`, { method: 'POST', headers: { 'Content-Type': 'text/plain' }, body: text })).json();
    const takeoffRun = deck.runs.find((r) => r.kind === 'takeoff');
    const landingRun = deck.runs.find((r) => r.kind === 'landing');
    assert.notEqual(takeoffRun.aircraft_id, landingRun.aircraft_id);
    await page.locator('#deck-file').setInputFiles(path.join(repo, 'tests/data/sample-deck.txt'));
    await page.getByTestId('use-deck').click();
    await run();
    assert.equal(sentTo('/v1/takeoff').at(-1).aircraft_id, takeoffRun.aircraft_id);
    assert.equal(sentTo('/v1/landing').at(-1).aircraft_id, landingRun.aircraft_id);
    assert.deepEqual(sentTo('/v1/landing').at(-1).rules, landingRun.landing_rules);
    // The page's landing is the deck's own landing run.
    assert.equal(number(await shown('landing-total-ft')), Number(landingRun.cases[0].landing.total_distance_ft.toFixed(1)));
    assert.equal(number(await shown('v1-kt')), Number(takeoffRun.cases[0].takeoff.v1_kt.toFixed(2)));
    assert.match(await shown('aircraft-note'), /Takeoff: the takeoff run of deck .* Landing: the landing run of deck/);
    // Back to the sample: no word of the deck stays.
    await page.locator('#aircraft').selectOption(SAMPLE.aircraft_id);
    await page.locator('#landing-aircraft').selectOption('');
    assert.equal((await shown('aircraft-note')).trim(), '');
    await page.getByTestId('close-deck').click();
    await sample();
  });

  test('a problem is brought into view and said in words; a bad JSON upload names the file, not an element id', T, async () => {
    const page = h.page;
    await page.evaluate(() => window.scrollTo(0, document.documentElement.scrollHeight));
    await page.locator('#w-runway_length_available_ft').fill('-100');
    await page.getByTestId('run').click();
    const problem = page.locator('[data-testid="problem"]').first();
    await problem.waitFor();
    await page.waitForSelector('body[data-state="done"]');
    const box = await problem.boundingBox();
    const height = page.viewportSize().height;
    assert.ok(box && box.y >= 0 && box.y + Math.min(box.height, 40) <= height, `the problem is at y=${box?.y}, the window ${height} px high`);
    await page.locator('#w-runway_length_available_ft').fill('3200');

    await page.locator('#aircraft-file').setInputFiles({ name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{not json') });
    const upload = page.locator('[data-testid="problem"][data-kinds~="aircraft-upload"]');
    await upload.waitFor();
    const words = await upload.innerText();
    assert.match(words, /The aircraft definition file is not valid JSON/);
    assert.ok(!words.includes('aircraft-file') && !words.includes('urn:'), words);
    await run();
  });

  test('an engine-out climb below zero at liftoff is said loudly, not in small grey text', T, async () => {
    await ensureSample();
    const page = h.page;
    const t = (await post('/v1/takeoff', { aircraft_id: SAMPLE.aircraft_id, conditions: SAMPLE.conditions, rules: SAMPLE.takeoff_rules })).json.result;
    const rate = Math.round(t.liftoff.climb_rate_available_fpm);
    assert.ok(rate < 0 && t.status === 'balanced');
    const climb = page.getByTestId('takeoff-climb');
    assert.ok(await climb.isVisible());
    assert.equal(await climb.getAttribute('data-state'), 'negative');
    assert.match(await climb.textContent(), new RegExp(`^No engine-out climb at liftoff: ${rate} ft/min\\.`));
    const style = await climb.evaluate((e) => ({ size: parseFloat(getComputedStyle(e).fontSize), weight: getComputedStyle(e.querySelector('strong')).fontWeight }));
    assert.ok(style.size >= 14 && Number(style.weight) >= 600, JSON.stringify(style));
    assert.match(await page.getByTestId('told-warnings').textContent(), new RegExp(`No engine-out climb at liftoff: with an engine failed the aircraft descends at ${-rate} ft/min`));
  });
}
