// build.mjs - bundle the dashboard: src/main.js (with uPlot) -> app.js, src/style.css (with
// uPlot's stylesheet) -> app.css, src/index.html copied. The daemon embeds the three files.
// Usage: node build.mjs OUTDIR            write the bundle (npm run build: OUTDIR = dist)
//        node build.mjs --check OUTDIR    fail when OUTDIR differs from a fresh build
// The output depends only on the sources and the locked package versions (no timestamps,
// no absolute paths), so the committed dist/ can be checked against its sources.
import * as esbuild from 'esbuild';
import { mkdir, readFile, writeFile } from 'node:fs/promises';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const check = args[0] === '--check';
const outdir = join(here, args[check ? 1 : 0] || 'dist');

const common = {
  bundle: true,
  minify: true,
  write: false,
  legalComments: 'eof', // uPlot's MIT notice stays in the bundle
  absWorkingDir: here,
  logLevel: 'warning',
};

async function build() {
  const js = await esbuild.build({
    ...common,
    entryPoints: ['src/main.js'],
    format: 'esm',
    target: 'es2020',
    outfile: 'app.js',
  });
  const css = await esbuild.build({
    ...common,
    entryPoints: ['src/style.css'],
    outfile: 'app.css',
  });
  return {
    'index.html': await readFile(join(here, 'src/index.html')),
    'app.js': Buffer.from(js.outputFiles[0].contents),
    'app.css': Buffer.from(css.outputFiles[0].contents),
  };
}

const files = await build();
if (check) {
  const stale = [];
  for (const [name, bytes] of Object.entries(files)) {
    const old = await readFile(join(outdir, name)).catch(() => null);
    if (!old || !old.equals(bytes)) stale.push(name);
  }
  if (stale.length) {
    console.error(`web/dist is not the build of web/src: ${stale.join(', ')} differ;` +
      ' run `npm ci && npm run build` in web/ and commit web/dist');
    process.exit(1);
  }
  console.log('web/dist matches web/src');
} else {
  await mkdir(outdir, { recursive: true });
  for (const [name, bytes] of Object.entries(files)) await writeFile(join(outdir, name), bytes);
  console.log(`wrote ${Object.keys(files).map((n) => join(outdir, n)).join(', ')}`);
}
