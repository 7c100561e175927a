// lifecycle.test.mjs - tests that start daemons of their own: CORS, overload (503), and a
// SIGTERM with requests in flight. Skipped against a deployed instance (no HHOSIM).
import assert from 'node:assert/strict';
import http from 'node:http';
import { test } from 'node:test';
import { local, postJson, request, startDaemon, validate } from './lib.mjs';

const P = '/v1/break-even';
// ~100k powers x 3 flows: tens of milliseconds of work, so requests overlap
const LONG = '{"power_kw": {"from": 0.1, "to": 9999, "step": 0.1}}';

test('CORS: preflight and the allow-origin header', local, async () => {
  const d = await startDaemon(['--cors-origin', 'https://dash.example']);
  try {
    const pre = await request('OPTIONS', P, {
      base: d.base,
      headers: { origin: 'https://dash.example', 'access-control-request-method': 'POST' },
    });
    assert.equal(pre.status, 204);
    assert.equal(pre.headers['access-control-allow-origin'], 'https://dash.example');
    assert.match(pre.headers['access-control-allow-methods'], /POST/);
    assert.match(pre.headers['access-control-allow-headers'], /Content-Type/i);
    const res = await postJson(P, '{}', { base: d.base, headers: { origin: 'https://dash.example' } });
    assert.equal(res.status, 200);
    assert.equal(res.headers['access-control-allow-origin'], 'https://dash.example');
    const err = await request('GET', '/nope', { base: d.base });
    assert.equal(err.headers['access-control-allow-origin'], 'https://dash.example');
  } finally {
    d.proc.kill('SIGTERM');
    assert.equal(await d.exited, 0);
  }
});

test('no CORS headers without --cors-origin', async () => {
  const res = await request('GET', '/healthz', { headers: { origin: 'https://dash.example' } });
  assert.equal(res.headers['access-control-allow-origin'], undefined);
});

test('overload: 503 with Retry-After beyond the slots and queue', local, async () => {
  const d = await startDaemon(['--threads', '1', '--queue', '0']);
  try {
    const all = await Promise.all(Array.from({ length: 8 }, () => postJson(P, LONG, { base: d.base })));
    const codes = all.map((r) => r.status);
    assert.ok(codes.includes(200), codes.join());
    assert.ok(codes.includes(503), codes.join());
    for (const r of all.filter((x) => x.status === 503)) {
      assert.equal(r.headers['retry-after'], '1');
      const p = validate(r, P, 'POST');
      assert.equal(p.type, 'https://hhosim.dev/problems/overloaded');
    }
    const m = await request('GET', '/metrics', { base: d.base });
    assert.match(m.text, /^hhosim_simulations_rejected_total [1-9]\d*$/m);
    assert.match(m.text, /^hhosim_http_requests_total\{endpoint="break-even",status="503"\} [1-9]/m);
  } finally {
    d.proc.kill('SIGTERM');
    assert.equal(await d.exited, 0);
  }
});

test('SIGTERM with requests in flight: all complete, /readyz 503, exit 0', local, async () => {
  const d = await startDaemon();
  const agent = new http.Agent({ keepAlive: true, maxSockets: 1 });
  const onAgent = (path) => new Promise((resolve, reject) => {
    const req = http.get(new URL(path, d.base), { agent }, (res) => {
      let t = '';
      res.on('data', (c) => { t += c; });
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, text: t }));
    });
    req.on('error', reject);
  });
  try {
    assert.equal((await onAgent('/readyz')).status, 200); // opens the kept-alive connection
    const expect = (await postJson(P, LONG, { base: d.base })).text;
    const flight = Array.from({ length: 16 }, () => postJson(P, LONG, { base: d.base }));
    for (let i = 0; i < 200; i++) { // until all 16 are in (the metrics request is the 17th)
      const m = await request('GET', '/metrics', { base: d.base });
      if (Number(m.text.match(/^hhosim_http_requests_in_flight (\d+)$/m)[1]) >= 17) break;
      await new Promise((r) => setTimeout(r, 5));
    }
    d.proc.kill('SIGTERM');
    let ready;
    for (let i = 0; i < 400; i++) { // until the signal thread has marked the daemon draining
      ready = await onAgent('/readyz');
      if (ready.status !== 200) break;
      await new Promise((r) => setTimeout(r, 5));
    }
    assert.equal(ready.status, 503);
    assert.equal(JSON.parse(ready.text).status, 'draining');
    assert.equal(ready.headers.connection, 'close');
    const done = await Promise.all(flight);
    for (const r of done) {
      assert.equal(r.status, 200);
      assert.equal(r.text, expect);
    }
    assert.equal(await d.exited, 0);
    await assert.rejects(request('GET', '/healthz', { base: d.base })); // no longer listening
    const lines = d.log().split('\n').filter((l) => / POST \/v1\/break-even 200 /.test(l));
    assert.equal(lines.length, 17); // one access-log line per request
    assert.match(lines[0], /^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z POST \/v1\/break-even 200 \d+ \d+us$/);
  } finally {
    agent.destroy();
    d.proc.kill('SIGKILL');
  }
});
