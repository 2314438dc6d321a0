// Runs the Khronos glTF validator (npm package gltf-validator) on a file; fails on any
// error or warning.  Usage: node validate_gltf.js VALIDATOR_PREFIX FILE.gltf
const fs = require('fs');
const validator = require(require('path').resolve(process.argv[2], 'node_modules', 'gltf-validator'));
const file = process.argv[3];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {uri: file, maxIssues: 100})
  .then((report) => {
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
    for (const m of i.messages) console.log(`  ${m.code} ${m.severity} ${m.pointer || ''} ${m.message}`);
    process.exit(i.numErrors + i.numWarnings === 0 ? 0 : 1);
  })
  .catch((e) => { console.error(e); process.exit(2); });
