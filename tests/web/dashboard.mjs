// dashboard.mjs - the dashboard at / in a real browser: Debian's chromium driven by
// playwright-core, against the daemon at BASE_URL. Prints one PASS:/FAIL: line per check.
// Environment: BASE_URL (required), SHOTS (screenshot folder, default build/screenshots),
// CHROMIUM (default /usr/bin/chromium).
import { execFileSync } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

const base = process.env.BASE_URL;
const shots = process.env.SHOTS || 'build/screenshots';
mkdirSync(shots, { recursive: true });
let failures = 0;

function check(name, ok, why = '') {
  console.log(ok ? `PASS: ${name}` : `FAIL: ${name}${why ? ` (${why})` : ''}`);
  if (!ok) failures++;
}

// Run fn as one check; an exception fails it with its message.
async function step(name, fn) {
  try {
    const why = await fn();
    check(name, !why, why || '');
  } catch (e) {
    check(name, false, String(e.message || e).split('\n')[0]);
  }
}

// the flags that keep Chromium off the (closed) network: docs/web.md
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync'],
});

// A page at the given size that records console errors and uncaught exceptions.
async function open(width, height) {
  const context = await browser.newContext({ viewport: { width, height }, acceptDownloads: true });
  const page = await context.newPage();
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
  await page.goto(`${base}/`);
  await page.waitForFunction(() => document.getElementById('status').textContent === 'Ready',
    null, { timeout: 20000 });
  return { context, page, errors };
}

// Submit the form and wait for the answer: the request sent and the response.
async function simulate(page) {
  const [response] = await Promise.all([
    page.waitForResponse((r) => r.url().endsWith('/v1/simulate') && r.request().method() === 'POST',
      { timeout: 120000 }),
    page.click('#run'),
  ]);
  await page.waitForFunction(() => !document.getElementById('run').disabled, null, { timeout: 120000 });
  return { request: JSON.parse(response.request().postData()), response };
}

// Per chart: canvas size, pixels near its first series' colour, and the legend's labels.
function inspectCharts(page) {
  return page.evaluate(() => [...document.querySelectorAll('.chart')].map((box) => {
    const canvas = box.querySelector('canvas');
    const labels = [...box.querySelectorAll('.u-legend .u-series .u-label')].map((e) => e.textContent);
    if (!canvas || !canvas.width || !canvas.height) return { id: box.id, empty: true, labels };
    const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
    let ink = 0;
    let blue = 0; // the first series is drawn in #1f6fd1 on every chart
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 3] === 0) continue;
      ink++;
      if (Math.abs(data[i] - 0x1f) < 40 && Math.abs(data[i + 1] - 0x6f) < 40 && Math.abs(data[i + 2] - 0xd1) < 40) blue++;
    }
    return { id: box.id, width: canvas.width, height: canvas.height, ink, blue, labels };
  }));
}

const { context, page, errors } = await open(1280, 800);

await step('page loads with no console error', () =>
  errors.length ? errors.join(' | ') : '');
await step('form filled from the service (presets and cycles)', async () => {
  const vehicles = await page.$$eval('#vehicle option', (o) => o.map((x) => x.value));
  const cycles = await page.$$eval('#cycle option', (o) => o.map((x) => x.value));
  if (!vehicles.includes('segment-b-diesel')) return `presets: ${vehicles}`;
  if (!cycles.includes('wltc-class3b') || !cycles.includes('nedc')) return `cycles: ${cycles}`;
  return '';
});

// --- a WLTC run from the form -------------------------------------------------------------
await page.selectOption('#cycle', 'wltc-class3b');
const run = await simulate(page);
let answerText = '';
await step('WLTC run answers 200', async () => {
  answerText = await run.response.text();
  return run.response.status() === 200 ? '' : `HTTP ${run.response.status()}`;
});
await step('WLTC run draws every plot (canvas with ink in the series colour)', async () => {
  const charts = await inspectCharts(page);
  if (charts.length !== 6) return `${charts.length} charts`;
  const bad = charts.filter((c) => c.empty || c.blue < 50 || c.width < 300);
  return bad.length ? bad.map((c) => `${c.id}: ${JSON.stringify(c)}`).join('; ') : '';
});
await step('every plot has its legend entries', async () => {
  const want = {
    'c-speed': ['reference (km/h)', 'driven (km/h)', 'gear'],
    'c-torque': ['engine torque (N·m)'],
    'c-rpm': ['engine speed (rpm)'],
    'c-power': ['engine power (kW)'],
    'c-fig5': ['1 l/min (%)', '5 l/min (%)', '30 l/min (%)', 'reference gain (%)'],
    'c-gain': ['1 l/min (%)', '5 l/min (%)', '30 l/min (%)', 'reference gain (%)'],
  };
  const charts = await inspectCharts(page);
  const bad = charts.filter((c) => !(want[c.id] || ['?']).every((l) => c.labels.includes(l)));
  return bad.map((c) => `${c.id}: ${c.labels.join(', ')}`).join('; ');
});
await step('every axis has a label with its unit', async () => {
  const labels = (await page.$$eval('.chart', (e) => e.map((x) => x.getAttribute('aria-label'))))
    .flatMap((l) => (l || '').split('; ')).filter(Boolean);
  const unitless = labels.filter((l) => !/\(.+\)|^gear$/.test(l));
  return labels.length >= 13 && !unitless.length ? '' : `${labels.length} labels: ${unitless}`;
});
await step('hover read-out shows the values under the cursor', async () => {
  const over = page.locator('#c-power .u-over');
  await over.scrollIntoViewIfNeeded();
  const box = await over.boundingBox();
  await over.hover({ position: { x: box.width * 0.8, y: box.height / 2 } });
  const v = await page.locator('#c-power .u-legend .u-series').nth(1).locator('.u-value').textContent();
  const t = await page.locator('#c-power .u-legend .u-series').nth(0).locator('.u-value').textContent();
  // the time charts share the cursor: the torque chart reads out the same second
  const t2 = await page.locator('#c-torque .u-legend .u-series').nth(0).locator('.u-value').textContent();
  return /\d/.test(v) && / s$/.test(t) && t2 === t ? '' : `read-out "${t}" "${v}", torque chart "${t2}"`;
});
await step('summary table shows the answer', async () => {
  const answer = JSON.parse(answerText);
  const text = await page.textContent('#summary');
  const fuel = String(Number(answer.summary.fuel_l_100km.toPrecision(4)));
  return text.includes('Fuel consumption') && text.includes(fuel) ? '' : `no ${fuel} in summary`;
});
await step('HHO table when the answer has the analysis', async () => {
  const answer = JSON.parse(answerText);
  const visible = await page.isVisible('#hho-section');
  if (!answer.hho) return visible ? 'shown without answer.hho' : '';
  const rows = await page.$$eval('#hho tr', (r) => r.length);
  const want = 1 + 2 * answer.hho.flows.length * (answer.hho.coupled ? 2 : 1);
  return visible && rows === want ? '' : `visible=${visible} rows=${rows}, want ${want}`;
});

await page.evaluate(() => window.scrollTo(0, 0));
await page.screenshot({ path: join(shots, 'dashboard-1280x800.png') });
await page.screenshot({ path: join(shots, 'dashboard-1280x800-full.png'), fullPage: true });

// --- downloads and the curl line ---------------------------------------------------------
await step('downloaded CSV has the service\'s time-series header', async () => {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#dl-csv')]);
  const csv = readFileSync(await dl.path(), 'utf8');
  const header = csv.slice(0, csv.indexOf('\n'));
  const flows = run.request.hho_flows_lpm;
  const want = ['t_s', 'v_ref_kmh', 'v_kmh', 'gear', 'engine_speed_rpm', 'engine_torque_nm',
    'engine_power_kw', ...flows.map((f) => `breakeven_gain_pct_${f}lpm`)];
  const cols = header.split(',');
  const missing = want.filter((c) => !cols.includes(c));
  if (missing.length) return `header lacks ${missing}: ${header}`;
  if (cols[0] !== 't_s') return `first column ${cols[0]}`;
  const rows = csv.trimEnd().split('\n').length - 1;
  const n = JSON.parse(answerText).time_series.t_s.length;
  return rows === n ? '' : `${rows} rows, ${n} points`;
});
await step('downloaded JSON is the answer on screen', async () => {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#dl-json')]);
  return readFileSync(await dl.path(), 'utf8') === answerText ? '' : 'differs from the answer';
});
await step('the curl line on screen reproduces the answer byte for byte', async () => {
  const line = await page.textContent('#curl');
  if (!line.startsWith(`curl -sS ${base}/v1/simulate `)) return `line: ${line.slice(0, 80)}`;
  const out = execFileSync('sh', ['-c', line], { encoding: 'utf8', maxBuffer: 64 << 20 });
  return out === answerText ? '' : `curl gave ${out.length} bytes, the page ${answerText.length}`;
});
await step('no console error during the run and downloads', () => (errors.length ? errors.join(' | ') : ''));

// --- the HHO strategy inputs, where the service has them ----------------------------------
if (await page.isVisible('#coupled')) {
  await page.check('#coupled');
  await page.fill('#bte_gain', '8');
  await page.selectOption('#cycle', 'nedc');
  const c = await simulate(page);
  await step('HHO inputs: a coupled NEDC run with an 8 % gain fills the coupled rows', async () => {
    if (c.response.status() !== 200) return `HTTP ${c.response.status()}`;
    if (!c.request.coupled || c.request.bte_gain.constant_pct !== 8) return JSON.stringify(c.request).slice(0, 120);
    const runs = await page.$$eval('#hho tr td:first-child', (t) => t.map((x) => x.textContent));
    return runs.includes('coupled') && runs.includes('quasi-static') ? '' : `runs: ${[...new Set(runs)]}`;
  });
  await page.uncheck('#coupled');
}

// --- a bad value: the API's message at its field -----------------------------------------
await page.fill('#hho_flows_lpm', '1, -5, 30');
await page.fill('#mass_kg', '-3');
const bad = await simulate(page);
await step('bad values: the API\'s messages shown at the fields they name', async () => {
  if (bad.response.status() !== 400) return `HTTP ${bad.response.status()}`;
  const problem = await bad.response.json();
  const want = { '/hho_flows_lpm/1': '#hho_flows_lpm', '/vehicle/mass_kg': '#mass_kg' };
  const why = [];
  for (const e of problem.errors) {
    const sel = want[e.field];
    if (!sel) continue;
    const label = page.locator('label', { has: page.locator(sel) });
    const msg = await label.locator('.field-error').textContent().catch(() => '');
    if (!msg.includes(e.message)) why.push(`${e.field}: "${msg}" lacks "${e.message}"`);
    if ((await page.getAttribute(sel, 'aria-invalid')) !== 'true') why.push(`${sel} not marked invalid`);
  }
  const seen = problem.errors.map((e) => e.field);
  for (const f of Object.keys(want)) if (!seen.includes(f)) why.push(`API did not name ${f}: ${seen}`);
  return why.join('; ');
});
await page.screenshot({ path: join(shots, 'dashboard-error-1280x800.png') });
await step('a bad value logs nothing but the 400 itself', () => {
  const other = errors.filter((e) => !/status of 400/.test(e));
  return other.length ? other.join(' | ') : '';
});
await context.close();

// --- a phone's width, with a pasted CSV cycle --------------------------------------------
{
  const { context: phone, page: p, errors: perr } = await open(390, 844);
  await p.selectOption('#cycle', ':custom');
  await p.fill('#csv', 't_s,v_kmh\n0,0\n5,0\n20,40\n60,40\n80,0\n90,0\n');
  const r = await simulate(p);
  await step('phone width: a pasted CSV cycle runs (custom t_s/v_kmh sent)', () =>
    r.response.status() === 200 && Array.isArray(r.request.cycle.t_s) && r.request.cycle.t_s.length === 6
      ? '' : `HTTP ${r.response.status()} ${JSON.stringify(r.request.cycle).slice(0, 80)}`);
  await step('phone width: no horizontal scrolling, charts fit the screen', async () => {
    const m = await p.evaluate(() => ({
      page: document.documentElement.scrollWidth,
      charts: Math.max(...[...document.querySelectorAll('.chart canvas')].map((c) => c.getBoundingClientRect().right)),
    }));
    return m.page <= 390 && m.charts <= 390 ? '' : JSON.stringify(m);
  });
  await step('phone width: every plot drawn', async () => {
    const bad = (await inspectCharts(p)).filter((c) => c.empty || c.blue < 20);
    return bad.map((c) => c.id).join(', ');
  });
  await step('phone width: no console error', () => (perr.length ? perr.join(' | ') : ''));
  await p.screenshot({ path: join(shots, 'dashboard-phone-390.png') });
  await p.locator('#c-fig5').screenshot({ path: join(shots, 'dashboard-phone-390-fig5.png') });
  await p.screenshot({ path: join(shots, 'dashboard-phone-390-full.png'), fullPage: true });
  await phone.close();
}

// --- the assets: types, and nothing else served under /assets/ ----------------------------
await step('assets served with their content types', async () => {
  const want = { '/': 'text/html', '/assets/app.js': 'text/javascript', '/assets/app.css': 'text/css' };
  const why = [];
  for (const [path, type] of Object.entries(want)) {
    const res = await fetch(base + path);
    const ct = res.headers.get('content-type') || '';
    if (res.status !== 200 || !ct.startsWith(type)) why.push(`${path}: ${res.status} ${ct}`);
  }
  const missing = await fetch(`${base}/assets/nothing.js`);
  if (missing.status !== 404) why.push(`/assets/nothing.js: ${missing.status}`);
  return why.join('; ');
});

await browser.close();
console.log(`screenshots in ${shots}`);
process.exit(failures ? 1 : 0);
