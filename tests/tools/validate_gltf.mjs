// Runs the Khronos glTF-Validator on one .glb/.gltf file.
// Prints "errors=N warnings=N infos=N" and the messages; exits 0 only when there are
// no errors and no warnings, 1 otherwise, 2 when the file cannot be read.
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate_gltf.mjs FILE');
  process.exit(2);
}
let bytes;
try {
  bytes = new Uint8Array(readFileSync(file));
} catch (e) {
  console.error(`${file}: ${e.message}`);
  process.exit(2);
}
const report = await validator.validateBytes(bytes, {
  uri: file,
  maxIssues: 50,
  externalResourceFunction: (uri) =>
    new Promise((resolve, reject) => {
      try { resolve(new Uint8Array(readFileSync(join(dirname(file), decodeURIComponent(uri))))); }
      catch (e) { reject(e.toString()); }
    }),
});
const issues = report.issues;
console.log(`errors=${issues.numErrors} warnings=${issues.numWarnings} infos=${issues.numInfos}`);
for (const m of issues.messages) {
  if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
}
process.exit(issues.numErrors === 0 && issues.numWarnings === 0 ? 0 : 1);
