// request.js - the form <-> the POST /v1/simulate request: building it (with the cycle CSV
// parsed here), the curl line that repeats it, and the API's errors put back at their fields.

const $ = (id) => document.getElementById(id);

const OVERRIDES = ['mass_kg', 'cd', 'frontal_area_m2', 'rolling_coeff'];
const NUMBERS = ['eta_ice0', 'eta_aux', 'reference_gain_pct'];

// A problem the page finds before asking the API, in the API's own shape.
class LocalError extends Error {
  constructor(field, message) {
    super(message);
    this.field = field;
  }
}

function number(id, field) {
  const el = $(id);
  if (el.value.trim() === '') {
    if (el.validity && el.validity.badInput) throw new LocalError(field, 'must be a number');
    return undefined; // the API's default
  }
  const x = Number(el.value);
  if (!Number.isFinite(x)) throw new LocalError(field, 'must be a number');
  return x;
}

// "t_s,v_kmh[,gear]" text -> {t_s, v_kmh[, gear]}. A first line of names picks the columns;
// without one the columns are t_s, v_kmh, gear in that order. Separators: comma, semicolon,
// tab or spaces.
export function parseCycleCsv(text) {
  const rows = text.split(/\r?\n/).map((l) => l.trim()).filter((l) => l && !l.startsWith('#'));
  if (rows.length === 0) throw new LocalError('/cycle/', 'paste or upload a CSV with t_s,v_kmh');
  const split = (l) => l.split(/\s*[,;\t]\s*|\s+/);
  let names = ['t_s', 'v_kmh', 'gear'];
  if (/[a-z]/i.test(rows[0])) names = split(rows.shift()).map((s) => s.toLowerCase());
  const col = (n) => names.indexOf(n);
  if (col('t_s') < 0 || col('v_kmh') < 0)
    throw new LocalError('/cycle/', 'the header must name the columns t_s and v_kmh');
  const out = { t_s: [], v_kmh: [] };
  if (col('gear') >= 0) out.gear = [];
  rows.forEach((line, i) => {
    const cells = split(line).map(Number);
    for (const k of Object.keys(out)) {
      const x = cells[col(k)];
      if (!Number.isFinite(x))
        throw new LocalError('/cycle/', `data row ${i + 1}: ${k} is not a number`);
      out[k].push(x);
    }
  });
  return out;
}

// The request for what the form shows. Throws LocalError for what cannot be sent at all.
export function buildRequest(features) {
  const req = {};
  const overrides = {};
  for (const k of OVERRIDES) {
    const x = number(k, `/vehicle/${k}`);
    if (x !== undefined) overrides[k] = x;
  }
  const preset = $('vehicle').value;
  req.vehicle = Object.keys(overrides).length ? { preset, ...overrides } : preset;
  req.cycle = $('cycle').value === ':custom' ? parseCycleCsv($('csv').value) : $('cycle').value;
  for (const k of NUMBERS) {
    const x = number(k, `/${k}`);
    if (x !== undefined) req[k] = x;
  }
  const flows = $('hho_flows_lpm').value.split(/[\s,;]+/).filter(Boolean);
  if (flows.length) {
    req.hho_flows_lpm = flows.map((s, i) => {
      const x = Number(s);
      if (!Number.isFinite(x)) throw new LocalError(`/hho_flows_lpm/${i}`, `"${s}" is not a number`);
      return x;
    });
  }
  if (features.hho) {
    if ($('eta_model').checked) req.eta_ice0 = 'model';
    const g = number('bte_gain', '/bte_gain');
    if (g !== undefined) req.bte_gain = { constant_pct: g };
    if (features.coupled && $('coupled').checked) req.coupled = true;
  }
  req.output = { interval_s: 1, time_series: true };
  return req;
}

// A shell line that sends the same request (single quotes, so only ' needs escaping).
export function curlCommand(req) {
  const body = JSON.stringify(req).replaceAll("'", "'\\''");
  return `curl -sS ${location.origin}/v1/simulate -H 'Content-Type: application/json' -d '${body}'`;
}

// The input a JSON Pointer names: the one whose data-field is the longest prefix of it on a
// segment boundary ("/vehicle/mass_kg" -> the mass field, "/vehicle/gear_ratio" -> the
// preset, "/cycle/t_s/3" -> the CSV box); null when none does.
export function fieldFor(pointer) {
  let best = null;
  let bestLen = -1;
  for (const el of document.querySelectorAll('[data-field]')) {
    if (el.closest('[hidden]')) continue;
    const f = el.dataset.field;
    const under = f.endsWith('/') ? pointer.startsWith(f) : pointer === f || pointer.startsWith(f + '/');
    if (under && f.length > bestLen) {
      best = el;
      bestLen = f.length;
    }
  }
  return best;
}

export function clearErrors() {
  for (const el of document.querySelectorAll('.field-error')) el.remove();
  for (const el of document.querySelectorAll('[aria-invalid]')) el.removeAttribute('aria-invalid');
  $('form-error').hidden = true;
  $('form-error').textContent = '';
}

function showAt(pointer, message) {
  const el = pointer ? fieldFor(pointer) : null;
  if (!el) {
    const box = $('form-error');
    box.hidden = false;
    box.textContent += (box.textContent ? '\n' : '') + (pointer ? `${pointer}: ` : '') + message;
    return;
  }
  el.setAttribute('aria-invalid', 'true');
  const span = document.createElement('span');
  span.className = 'field-error err';
  span.dataset.pointer = pointer;
  // the pointer is shown when it says more than the field does (an element of a list)
  span.textContent = pointer !== el.dataset.field ? `${pointer}: ${message}` : message;
  el.closest('label').append(span);
}

// Errors of an RFC 9457 problem (or a LocalError) at their fields; the first one focused.
export function showErrors(problem) {
  clearErrors();
  if (problem instanceof LocalError) {
    showAt(problem.field, problem.message);
  } else if (problem.errors && problem.errors.length) {
    for (const e of problem.errors) showAt(e.field, e.message);
  } else {
    showAt(null, `${problem.title || 'Error'}${problem.detail ? ': ' + problem.detail : ''}`);
  }
  const first = document.querySelector('[aria-invalid]');
  if (first) first.focus();
}

export function isLocalError(e) {
  return e instanceof LocalError;
}
