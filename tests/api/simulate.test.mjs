// simulate.test.mjs - POST /v1/simulate and the vehicle presets: same bytes as the command
// line (JSON and CSV), the contract's examples, errors, and 64 simulations at once.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { SPEC, cli, postJson, problemLines, request, validate } from './lib.mjs';

const P = '/v1/simulate';
const op = SPEC.paths[P].post;
const SUMMARY = '{"cycle": "wltc-class3b", "output": {"time_series": false}}';
const SERIES = '{"cycle": "wltc-class3b"}';

test('simulate, summary only: valid and byte-identical to `hhosim simulate`', async () => {
  const res = await postJson(P, SUMMARY);
  assert.equal(res.status, 200);
  const body = validate(res, P, 'POST');
  assert.equal(body.inputs.cycle, 'wltc-class3b');
  assert.equal(body.time_series, undefined);
  if (process.env.HHOSIM) assert.equal(res.text, cli(['simulate'], SUMMARY).stdout);
});

test('simulate with the 1 Hz series: valid and byte-identical', async () => {
  const res = await postJson(P, SERIES);
  assert.equal(res.status, 200);
  const body = validate(res, P, 'POST');
  assert.equal(body.time_series.t_s.length, 1801);
  if (process.env.HHOSIM) assert.equal(res.text, cli(['simulate'], SERIES).stdout);
});

test('Accept: text/csv gives the series as CSV, byte-identical to `hhosim simulate --csv`', async () => {
  const res = await postJson(P, SERIES, { headers: { accept: 'text/csv' } });
  assert.equal(res.status, 200);
  assert.match(res.headers['content-type'], /^text\/csv/);
  validate(res, P, 'POST');
  assert.match(res.text, /^t_s,v_ref_kmh,v_kmh,/);
  assert.equal(res.text.trimEnd().split(/\r?\n/).length, 1802);
  if (process.env.HHOSIM) assert.equal(res.text, cli(['simulate', '--csv'], SERIES).stdout);
});

test('the simulate examples of the contract are real answers', async () => {
  const answers = op.responses['200'].content['application/json'].examples;
  for (const [name, ex] of Object.entries(op.requestBody.content['application/json'].examples)) {
    const res = await postJson(P, JSON.stringify(ex.value));
    assert.equal(res.status, 200, name);
    assert.deepEqual(JSON.parse(res.text), answers[name].value, name);
  }
});

test('simulate errors: 400 with the command line\'s messages, 404 for an unknown preset', async () => {
  const bad = '{"cycle": "nedc", "solver": {"dt_s": 5}, "vehicle": {"mass_kg": -1}}';
  const res = await postJson(P, bad);
  assert.equal(res.status, 400);
  const p = validate(res, P, 'POST');
  if (process.env.HHOSIM) assert.equal(cli(['simulate'], bad).stderr, problemLines(p));
  const nf = await postJson(P, '{"vehicle": "no-such-car"}');
  assert.equal(nf.status, 404);
  validate(nf, P, 'POST');
  const nc = await postJson(P, '{"cycle": "no-such-cycle"}');
  assert.equal(nc.status, 404);
});

test('64 concurrent simulations all return the same, correct body', async () => {
  const all = await Promise.all(Array.from({ length: 64 }, () => postJson(P, SUMMARY)));
  const expect = process.env.HHOSIM ? cli(['simulate'], SUMMARY).stdout : all[0].text;
  for (const r of all) {
    assert.equal(r.status, 200);
    assert.equal(r.text, expect);
  }
  validate(all[0], P, 'POST');
});

test('GET /v1/vehicles and /v1/vehicles/{name}: valid, byte-identical, real example', async () => {
  const list = await request('GET', '/v1/vehicles');
  assert.equal(list.status, 200);
  const body = validate(list, '/v1/vehicles', 'GET');
  assert.deepEqual(body, SPEC.paths['/v1/vehicles'].get.responses['200'].content['application/json'].example);
  if (process.env.HHOSIM) assert.equal(list.text, cli(['vehicles']).stdout);
  for (const v of body.vehicles) {
    const one = await request('GET', `/v1/vehicles/${v.name}`);
    assert.equal(one.status, 200);
    assert.deepEqual(validate(one, '/v1/vehicles/{name}', 'GET'), v);
    if (process.env.HHOSIM) assert.equal(one.text, cli(['vehicle', v.name]).stdout);
  }
});

test('unknown vehicle preset: 404 problem', async () => {
  const res = await request('GET', '/v1/vehicles/no-such-car');
  assert.equal(res.status, 404);
  validate(res, '/v1/vehicles/{name}', 'GET');
});
