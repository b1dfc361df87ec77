// gltf_validate.js: runs the Khronos glTF validator (npm package
// gltf-validator) on a .glb or .gltf file and prints the issue counts.
//
//   node tests/tools/gltf_validate.js FILE.glb
//
// Prints "errors=N warnings=N infos=N hints=N", then the errors and warnings,
// one a line. Exit 0 without errors, 1 with errors, 2 when the file cannot be
// read or validated, 3 when the gltf-validator module is not installed (so a
// test can skip the check rather than fail).
'use strict';

const fs = require('fs');
const path = require('path');

function loadValidator() {
  try {
    return require('gltf-validator');
  } catch (e) {
    // Installed with `npm install -g`: not on require's path by default.
    const roots = [path.join(path.dirname(process.execPath), '..', 'lib', 'node_modules')];
    try {
      roots.push(require('child_process').execSync('npm root -g', {stdio: ['ignore', 'pipe', 'ignore']})
        .toString().trim());
    } catch (e2) { /* no npm: the first guess is all there is */ }
    for (const root of roots) {
      try { return require(path.join(root, 'gltf-validator')); } catch (e3) { /* next */ }
    }
  }
  return null;
}

async function main() {
  const file = process.argv[2];
  if (!file) {
    console.error('usage: node gltf_validate.js FILE.glb');
    return 2;
  }
  const validator = loadValidator();
  if (!validator) {
    console.error('gltf_validate: the gltf-validator module is not installed (npm install -g gltf-validator)');
    return 3;
  }
  let bytes;
  try {
    bytes = fs.readFileSync(file);
  } catch (e) {
    console.error(`gltf_validate: ${file}: ${e.message}`);
    return 2;
  }
  let report;
  try {
    report = await validator.validateBytes(new Uint8Array(bytes), {uri: path.basename(file), maxIssues: 100});
  } catch (e) {
    console.error(`gltf_validate: ${file}: ${e}`);
    return 2;
  }
  const is = report.issues;
  console.log(`errors=${is.numErrors} warnings=${is.numWarnings} infos=${is.numInfos} hints=${is.numHints}`);
  for (const m of is.messages) {
    if (m.severity <= 1) console.log(`${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  return is.numErrors > 0 ? 1 : 0;
}

main().then((code) => process.exit(code));
