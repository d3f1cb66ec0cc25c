// Runs the Khronos glTF validator (npm package gltf-validator) on .glb files.
// Usage: node validate_glb.js FILE.glb...   (GLTF_VALIDATOR_DIR: where the
// package is, e.g. build/node/node_modules/gltf-validator)
// Exit: 0 all valid (0 errors), 1 errors found, 77 validator not installed (skip).
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
const where = process.env.GLTF_VALIDATOR_DIR || 'gltf-validator';
try {
  validator = require(where);
} catch (e) {
  console.log(`SKIP: the glTF validator is not installed (looked for ${where}); ` +
              'install it with: npm install --prefix build/node gltf-validator');
  process.exit(77);
}

async function main(files) {
  if (files.length === 0) {
    console.log('no files given');
    return 1;
  }
  let failed = 0;
  for (const file of files) {
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes, {uri: path.basename(file), maxIssues: 100});
    const issues = report.issues;
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings, ` +
                `${issues.numInfos} infos, ${issues.numHints} hints (validator ${report.validatorVersion})`);
    for (const message of issues.messages) {
      const severity = ['error', 'warning', 'info', 'hint'][message.severity];
      console.log(`  ${severity} ${message.code} at ${message.pointer || '-'}: ${message.message}`);
    }
    if (issues.numErrors > 0) failed += 1;
  }
  return failed > 0 ? 1 : 0;
}

main(process.argv.slice(2)).then((code) => process.exit(code), (error) => {
  console.log(`validator failed: ${error}`);
  process.exit(1);
});
