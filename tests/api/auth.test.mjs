// auth.test.mjs - `--auth-token-file`: the 401 answers against the contract's Unauthorized
// response (problem+json, WWW-Authenticate), the exempt probes, and a correct token.
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import test from 'node:test';
import { local, postJson, request, startDaemon, validate, SPEC } from './lib.mjs';

const TOKEN = 'hhosim-test-token-0123456789abcdef';

test('contract: bearerAuth scheme, optional globally, probes exempt, 401 elsewhere', () => {
  assert.equal(SPEC.components.securitySchemes.bearerAuth.scheme, 'bearer');
  assert.deepEqual(SPEC.security, [{}, { bearerAuth: [] }]);
  for (const [path, ops] of Object.entries(SPEC.paths)) {
    for (const [method, op] of Object.entries(ops)) {
      if (['/healthz', '/livez', '/readyz'].includes(path)) assert.deepEqual(op.security, [{}], path);
      else assert.ok(op.responses['401'], `${method} ${path} documents 401`);
    }
  }
});

test('auth: missing and wrong tokens are 401 as the contract says, a correct one passes', local, async () => {
  const dir = mkdtempSync(join(tmpdir(), 'hhosim-auth-'));
  writeFileSync(join(dir, 'token'), `${TOKEN}\n`);
  const d = await startDaemon(['--auth-token-file', join(dir, 'token')]);
  try {
    const none = await request('GET', '/v1/cycles', { base: d.base });
    assert.equal(none.status, 401);
    assert.equal(none.headers['www-authenticate'], 'Bearer realm="hhosim"');
    assert.equal(validate(none, '/v1/cycles', 'GET').type, 'https://hhosim.dev/problems/unauthorized');
    const wrong = await postJson('/v1/simulate', '{}', { base: d.base, headers: { authorization: `Bearer ${TOKEN}x` } });
    assert.equal(wrong.status, 401);
    assert.match(wrong.headers['www-authenticate'], /^Bearer realm="hhosim", error="invalid_token"$/);
    validate(wrong, '/v1/simulate', 'POST');
    const m = await request('GET', '/metrics', { base: d.base });
    validate(m, '/metrics', 'GET');
    for (const p of ['/healthz', '/livez', '/readyz']) {
      const r = await request('GET', p, { base: d.base });
      assert.equal(r.status, 200, p);
      validate(r, p, 'GET');
    }
    const ok = await postJson('/v1/break-even', '{"power_kw":[1,10]}', { base: d.base, headers: { authorization: `Bearer ${TOKEN}` } });
    assert.equal(ok.status, 200);
    validate(ok, '/v1/break-even', 'POST');
  } finally {
    d.proc.kill('SIGTERM');
    assert.equal(await d.exited, 0);
    rmSync(dir, { recursive: true, force: true });
  }
});
