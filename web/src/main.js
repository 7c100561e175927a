// main.js - the dashboard: fills the form from the service (/v1/vehicles, /v1/cycles), sends
// POST /v1/simulate and shows the answer: tables, figures, downloads and the curl line.
import { buildRequest, clearErrors, curlCommand, isLocalError, showErrors } from './request.js';
import { drawAll } from './plots.js';
import { hhoTable, summaryTable } from './tables.js';

const $ = (id) => document.getElementById(id);
const features = { hho: false, coupled: false };
let last = null; // {request, answer, text} of the run on screen

async function getJSON(path) {
  const res = await fetch(path, { headers: { Accept: 'application/json' } });
  if (!res.ok) throw new Error(`${path}: HTTP ${res.status}`);
  return res.json();
}

function status(text) {
  $('status').textContent = text;
}

function option(value, text, title) {
  const o = document.createElement('option');
  o.value = value;
  o.textContent = text;
  if (title) o.title = title;
  return o;
}

// Placeholders show the preset's values, which a blank field keeps.
function showPreset(vehicles) {
  const v = vehicles.find((x) => x.name === $('vehicle').value);
  for (const k of ['mass_kg', 'cd', 'frontal_area_m2', 'rolling_coeff'])
    $(k).placeholder = v && v[k] != null ? String(v[k]) : '';
}

async function init() {
  const [vehicles, cycles, contract] = await Promise.all([
    getJSON('/v1/vehicles'),
    getJSON('/v1/cycles'),
    fetch('/openapi.yaml').then((r) => (r.ok ? r.text() : '')),
  ]);
  for (const v of vehicles.vehicles) $('vehicle').append(option(v.name, v.name));
  $('vehicle').addEventListener('change', () => showPreset(vehicles.vehicles));
  showPreset(vehicles.vehicles);

  for (const c of cycles.cycles) {
    const text = `${c.name} — ${Math.round(c.duration_s)} s, ${c.distance_km.toFixed(1)} km`;
    $('cycle').append(option(c.name, text, c.description));
  }
  $('cycle').append(option(':custom', 'custom: CSV (paste or upload)'));
  const wltc = cycles.cycles.find((c) => c.name.startsWith('wltc-class3b'));
  if (wltc) $('cycle').value = wltc.name;
  const syncCustom = () => { $('custom').hidden = $('cycle').value !== ':custom'; };
  $('cycle').addEventListener('change', syncCustom);
  syncCustom();

  // The HHO strategy inputs appear when the service's contract names them, or else once an
  // answer echoes them in its inputs.
  detect(/\bbte_gain\b/.test(contract), /\bcoupled\b/.test(contract));
  $('eta_model').addEventListener('change', () => { $('eta_ice0').disabled = $('eta_model').checked; });
}

function detect(hho, coupled) {
  features.hho ||= hho;
  features.coupled ||= hho && coupled;
  $('hho-inputs').hidden = !features.hho;
  $('coupled-label').hidden = !features.coupled;
}

async function run(event) {
  event.preventDefault();
  clearErrors();
  let request;
  try {
    request = buildRequest(features);
  } catch (e) {
    if (isLocalError(e)) return showErrors(e);
    throw e;
  }
  $('run').disabled = true;
  status('Simulating…');
  const t0 = performance.now();
  try {
    const res = await fetch('/v1/simulate', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json', Accept: 'application/json' },
      body: JSON.stringify(request),
    });
    const text = await res.text();
    let answer;
    try {
      answer = JSON.parse(text);
    } catch {
      answer = { title: `HTTP ${res.status}`, detail: text.slice(0, 200) };
    }
    if (!res.ok) {
      $('results').classList.add('stale'); // what is shown is the previous request's
      showErrors(answer);
      status(`HTTP ${res.status}`);
      return;
    }
    last = { request, answer, text };
    show(last);
    // on a narrow screen the results are below the form
    if (matchMedia('(max-width: 900px)').matches) $('results').scrollIntoView();
    status(`Done in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
  } catch (e) {
    showErrors({ title: 'The service did not answer', detail: String(e.message || e) });
    status('');
  } finally {
    $('run').disabled = false;
  }
}

function show({ request, answer }) {
  $('results').hidden = false;
  $('results').classList.remove('stale');
  detect('bte_gain' in answer.inputs, 'coupled' in answer.inputs);
  summaryTable(answer);
  hhoTable(answer);
  drawAll(answer);
  $('curl').textContent = curlCommand(request);
}

function download(name, type, text) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(new Blob([text], { type }));
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

// The time series as the service writes it (the bytes of `hhosim simulate --csv`).
async function downloadCsv() {
  const res = await fetch('/v1/simulate', {
    method: 'POST',
    headers: { 'Content-Type': 'application/json', Accept: 'text/csv' },
    body: JSON.stringify(last.request),
  });
  const text = await res.text();
  if (!res.ok) return showErrors(JSON.parse(text));
  download(`${baseName()}.csv`, 'text/csv', text);
}

function baseName() {
  const c = last.request.cycle;
  return `hhosim-${typeof c === 'string' ? c : 'custom'}`;
}

$('form').addEventListener('submit', run);
$('dl-json').addEventListener('click', () => download(`${baseName()}.json`, 'application/json', last.text));
$('dl-csv').addEventListener('click', downloadCsv);
$('copy-curl').addEventListener('click', () => navigator.clipboard.writeText($('curl').textContent).then(
  () => status('curl line copied'), () => status('select the text to copy it')));
$('csvfile').addEventListener('change', async () => {
  const f = $('csvfile').files[0];
  if (f) $('csv').value = await f.text();
});

init().then(() => status('Ready'), (e) => showErrors({ title: 'Could not load the presets', detail: e.message }));
