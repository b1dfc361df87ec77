// gltf_validate.js: runs the Khronos glTF validator (npm package
// gltf-validator) on a .glb or .gltf file and prints the issue counts.
//
//   node tests/tools/gltf_validate.js FILE.glb
//
// Prints "errors=N warnings=N infos=N hints=N", then the errors and warnings,
// one a line. Exit 0 without errors, 1 with errors, 2 when the file cannot be
// read or validated, 3 when the gltf-validator module is not installed.
//
// The module is the version pinned in package.json and package-lock.json
// beside this file, which `make deps` installs into node_modules/ here (npm
// ci); it is loaded from there by path, from nowhere else (not NODE_PATH, not
// a global install), so every run validates with the same version.
'use strict';

const fs = require('fs');
const path = require('path');

const MODULE = path.join(__dirname, 'node_modules', 'gltf-validator');

function loadValidator() {
  try {
    return require(MODULE);
  } catch (e) {
    if (e.code === 'MODULE_NOT_FOUND' && String(e.message).includes(MODULE)) return null;
    // there, but it does not load: not a validation error
    console.error(`gltf_validate: ${MODULE}: ${e.message}`);
    process.exit(2);
  }
}

async function main() {
  const file = process.argv[2];
  if (!file) {
    console.error('usage: node gltf_validate.js FILE.glb');
    return 2;
  }
  const validator = loadValidator();
  if (!validator) {
    console.error(`gltf_validate: the gltf-validator module is not installed in ${MODULE} (run \`make deps\`)`);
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
    // maxIssues 0: no cap. The validator stops at its cap whatever the
    // severity, and an instanced file has hundreds of infos (each prototype's
    // TEXCOORD_0 is 'unused' without a texture), which would hide its errors.
    report = await validator.validateBytes(new Uint8Array(bytes), {uri: path.basename(file), maxIssues: 0});
  } catch (e) {
    console.error(`gltf_validate: ${file}: ${e}`);
    return 2;
  }
  const is = report.issues;
  console.log(`errors=${is.numErrors} warnings=${is.numWarnings} infos=${is.numInfos} hints=${is.numHints}`);
  for (const m of is.messages.filter((m) => m.severity <= 1).slice(0, 50)) {
    console.log(`${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  return is.numErrors > 0 ? 1 : 0;
}

main().then((code) => process.exit(code));
