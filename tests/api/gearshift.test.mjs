// gearshift.test.mjs - POST /v1/gearshift (UN GTR 15 Annex 2): valid against the contract,
// byte-identical to `hhosim gearshift`, the contract's example a real answer, errors, and the
// simulate request driving WLTC in these gears.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { SPEC, cli, postJson, problemLines, validate } from './lib.mjs';

const P = '/v1/gearshift';
const op = SPEC.paths[P].post;
const WLTC = '{"cycle": "wltc-class3b"}';

test('gearshift on WLTC 3b: valid, one gear per second, byte-identical to the command line', async () => {
  const res = await postJson(P, WLTC);
  assert.equal(res.status, 200);
  const body = validate(res, P, 'POST');
  assert.equal(body.gear.length, 1801);
  assert.equal(body.clutch.length, 1801);
  // Annex 2 para 5(c): the average gear over v >= 1 km/h, to 4 decimals, from the gears sent
  let sum = 0, n = 0;
  body.v_kmh.forEach((v, i) => { if (v >= 1) { sum += body.gear[i]; n++; } });
  assert.equal(Math.round((sum / n) * 1e4) / 1e4, body.summary.average_gear);
  if (process.env.HHOSIM) assert.equal(res.text, cli(['gearshift'], WLTC).stdout);
});

test('the gearshift example of the contract is a real answer', async () => {
  const answers = op.responses['200'].content['application/json'].examples;
  for (const [name, ex] of Object.entries(op.requestBody.content['application/json'].examples)) {
    const res = await postJson(P, JSON.stringify(ex.value));
    assert.equal(res.status, 200, name);
    assert.deepEqual(JSON.parse(res.text), answers[name].value, name);
  }
});

test('gearshift errors: 400 naming the Annex 2 inputs, the command line\'s messages', async () => {
  const bad = '{"vehicle": {"gtr15": {"p_rated_kw": 1}}}';
  const res = await postJson(P, bad);
  assert.equal(res.status, 400);
  const p = validate(res, P, 'POST');
  assert.ok(p.errors.some((e) => e.field === '/vehicle/gtr15/n_idle_rpm'));
  if (process.env.HHOSIM) assert.equal(cli(['gearshift'], bad).stderr, problemLines(p));
  const nc = await postJson(P, '{"cycle": "no-such-cycle"}');
  assert.equal(nc.status, 404);
});

test('simulate drives WLTC in the Annex 2 gears of the same vehicle', async () => {
  const gs = JSON.parse((await postJson(P, WLTC)).text);
  const sim = await postJson('/v1/simulate', '{"cycle": "wltc-class3b", "output": {"time_series": false}}');
  const body = validate(sim, '/v1/simulate', 'POST');
  assert.equal(body.summary.gear_source, 'gtr15');
  assert.equal(body.summary.gtr15_average_gear, gs.summary.average_gear);
});
