// cycles.test.mjs - the cycle library: same bytes as the command line, CSV, errors.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { SPEC, cli, local, problemLines, request, validate } from './lib.mjs';

test('GET /v1/cycles matches the contract and its example', async () => {
  const res = await request('GET', '/v1/cycles');
  assert.equal(res.status, 200);
  const body = validate(res, '/v1/cycles', 'GET');
  assert.deepEqual(body, SPEC.paths['/v1/cycles'].get.responses['200'].content['application/json'].example);
});

test('GET /v1/cycles is byte-identical to `hhosim cycles`', local, async () => {
  const res = await request('GET', '/v1/cycles');
  assert.equal(res.text, cli(['cycles']).stdout);
});

test('every cycle is valid, and byte-identical to `hhosim cycle NAME`', async () => {
  const list = JSON.parse((await request('GET', '/v1/cycles')).text);
  for (const c of list.cycles) {
    const res = await request('GET', `/v1/cycles/${c.name}`);
    assert.equal(res.status, 200, c.name);
    const body = validate(res, '/v1/cycles/{name}', 'GET');
    assert.equal(body.t_s.length, c.points);
    assert.equal('gear' in body, c.has_gears);
    if (process.env.HHOSIM) assert.equal(res.text, cli(['cycle', c.name]).stdout);
  }
});

test('the us06 example is the real answer', async () => {
  const res = await request('GET', '/v1/cycles/us06');
  const ex = SPEC.paths['/v1/cycles/{name}'].get.responses['200'].content['application/json'].example;
  assert.deepEqual(JSON.parse(res.text), ex);
});

test('alias wltc names wltc-class3b', async () => {
  const a = await request('GET', '/v1/cycles/wltc');
  const b = await request('GET', '/v1/cycles/wltc-class3b');
  assert.equal(a.status, 200);
  assert.equal(a.text, b.text);
});

test('?format=csv and Accept: text/csv give the CSV with a header row', async () => {
  const json = JSON.parse((await request('GET', '/v1/cycles/nedc')).text);
  for (const res of [await request('GET', '/v1/cycles/nedc?format=csv'),
    await request('GET', '/v1/cycles/nedc', { headers: { accept: 'text/csv' } })]) {
    assert.equal(res.status, 200);
    assert.match(res.headers['content-type'], /^text\/csv/);
    validate(res, '/v1/cycles/{name}', 'GET');
    const rows = res.text.trimEnd().split('\r\n');
    assert.equal(rows[0], 't_s,v_kmh,gear');
    assert.equal(rows.length, json.t_s.length + 1);
    const last = rows.at(-1).split(',').map(Number);
    assert.deepEqual(last, [json.t_s.at(-1), json.v_kmh.at(-1), json.gear.at(-1)]);
  }
});

test('unknown cycle: 404 with the command line\'s message', async () => {
  const res = await request('GET', '/v1/cycles/no-such-cycle');
  assert.equal(res.status, 404);
  const p = validate(res, '/v1/cycles/{name}', 'GET');
  assert.match(p.detail, /no cycle named 'no-such-cycle'/);
  if (process.env.HHOSIM) {
    const c = cli(['cycle', 'no-such-cycle']);
    assert.equal(c.code, 2);
    assert.equal(c.stderr, problemLines(p));
  }
});

test('bad ?format: 400', async () => {
  const res = await request('GET', '/v1/cycles/nedc?format=xml');
  assert.equal(res.status, 400);
  validate(res, '/v1/cycles/{name}', 'GET');
});

test('POST on a cycle: 405 with Allow', async () => {
  const res = await request('POST', '/v1/cycles/nedc', { body: '{}', headers: { 'content-type': 'application/json' } });
  assert.equal(res.status, 405);
  assert.equal(res.headers.allow, 'GET, HEAD, OPTIONS');
});
