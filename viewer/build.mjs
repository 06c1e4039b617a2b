// Bundles the viewer's JavaScript (src/main.js and what it imports: uPlot, three.js) into one
// minified IIFE script that the C++ side inlines into every page it writes.
//   node build.mjs OUT_FILE [NODE_MODULES_DIR]
// NODE_MODULES_DIR: where `npm ci` put the packages (the build folder); default ./node_modules.
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT_FILE [NODE_MODULES_DIR]');
  process.exit(2);
}
const modules = path.resolve(process.argv[3] ?? path.join(here, 'node_modules'));
// esbuild from the packages npm ci installed (ESM imports do not follow NODE_PATH)
const esbuild = createRequire(path.join(modules, 'index.js'))('esbuild');
await esbuild.build({
  entryPoints: [path.join(here, 'src', 'main.js')],
  outfile: out,
  bundle: true,
  minify: true,
  format: 'iife',
  target: ['es2020'],
  nodePaths: [modules],
  loader: { '.css': 'text' },
  legalComments: 'eof',
  logLevel: 'warning',
});
