// health.test.mjs - probes, metrics, the embedded contract, method and Accept errors.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { SPEC, SPEC_TEXT, request, validate } from './lib.mjs';

for (const path of ['/healthz', '/livez', '/readyz']) {
  test(`GET ${path} answers ok with the version`, async () => {
    const res = await request('GET', path);
    assert.equal(res.status, 200);
    const body = validate(res, path, 'GET');
    assert.deepEqual(body, { status: 'ok', version: SPEC.info.version });
  });
}

test('HEAD /healthz: headers only', async () => {
  const res = await request('HEAD', '/healthz');
  assert.equal(res.status, 200);
  assert.equal(res.text, '');
});

test('GET /metrics: Prometheus text with the documented families', async () => {
  await request('GET', '/healthz');
  const res = await request('GET', '/metrics');
  assert.equal(res.status, 200);
  validate(res, '/metrics', 'GET');
  assert.match(res.headers['content-type'], /^text\/plain; version=0\.0\.4/);
  assert.match(res.text, /^hhosim_http_requests_total\{endpoint="healthz",status="200"\} [1-9]\d*$/m);
  assert.match(res.text, /^hhosim_http_request_duration_seconds_bucket\{endpoint="healthz",le="\+Inf"\} \d+$/m);
  assert.match(res.text, /^hhosim_http_requests_in_flight [1-9]\d*$/m); // this request
  assert.match(res.text, /^hhosim_simulation_slots \d+$/m);
  for (const line of res.text.split('\n').filter((l) => l && !l.startsWith('#')))
    assert.match(line, /^[a-z_]+(\{[^}]*\})? [0-9.e+-]+$/, line);
});

test('GET /openapi.yaml is this contract, byte for byte', async () => {
  const res = await request('GET', '/openapi.yaml');
  assert.equal(res.status, 200);
  assert.equal(res.headers['content-type'], 'application/yaml');
  assert.equal(res.text, SPEC_TEXT);
});

test('405 with Allow on a wrong method', async () => {
  const res = await request('DELETE', '/healthz');
  assert.equal(res.status, 405);
  assert.equal(res.headers.allow, 'GET, HEAD, OPTIONS');
  const p = validate({ ...res, status: 406 }, '/healthz', 'GET'); // same Problem schema
  assert.equal(p.status, 405);
});

test('404 problem on an unknown path', async () => {
  const res = await request('GET', '/v2/nothing');
  assert.equal(res.status, 404);
  assert.equal(res.headers['content-type'], 'application/problem+json');
  const p = validate(res, '/v1/cycles/{name}', 'GET');
  assert.equal(p.type, 'https://hhosim.dev/problems/not-found');
});

test('406 when Accept excludes JSON', async () => {
  const res = await request('GET', '/healthz', { headers: { accept: 'text/html' } });
  assert.equal(res.status, 406);
  validate(res, '/healthz', 'GET');
  const ok = await request('GET', '/healthz', { headers: { accept: 'text/html, application/*;q=0.5' } });
  assert.equal(ok.status, 200);
});

test('OPTIONS answers 204 with Allow', async () => {
  const res = await request('OPTIONS', '/v1/break-even');
  assert.equal(res.status, 204);
  assert.equal(res.headers.allow, 'POST, OPTIONS');
});
