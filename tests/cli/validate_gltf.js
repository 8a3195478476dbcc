// Validates glTF files with the Khronos glTF Validator (npm package gltf-validator); exits 1
// if any file has an error. Usage: node validate_gltf.js VALIDATOR_DIR FILE...
const fs = require('fs');
const path = require('path');
const validator = require(path.join(process.argv[2], 'node_modules', 'gltf-validator'));
(async () => {
  let failed = 0;
  for (const file of process.argv.slice(3)) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      uri: path.basename(file),
      externalResourceFunction: (uri) => Promise.reject(new Error('unexpected external resource ' + uri)),
    });
    const n = report.issues;
    console.log(`${file}: ${n.numErrors} errors, ${n.numWarnings} warnings, ${n.numInfos} infos (validator ${report.validatorVersion})`);
    for (const m of n.messages) if (m.severity <= 1) console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer}: ${m.message}`);
    if (n.numErrors > 0) failed = 1;
  }
  process.exit(failed);
})().catch((e) => { console.error('validate_gltf: ' + e.message); process.exit(2); });
