// The Khronos glTF-Validator on character exports: each export must have 0 errors, and no
// warning its input does not have already (the user's own file may carry warnings the export
// keeps, e.g. the VALID avatar's 7 MESH_PRIMITIVE_GENERATED_TANGENT_SPACE and 7
// NODE_SKINNED_MESH_LOCAL_TRANSFORMS; a new glTF from OBJ has no input: 0 warnings).
// Usage: node character_validate.js VALIDATOR_PACKAGE_DIR EXPORT INPUT|- [EXPORT INPUT|-]...
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require(path.resolve(process.argv[2]));

async function report(file) {
  const r = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file), maxIssues: 1000,
    externalResourceFunction: (uri) => Promise.reject(new Error('external resource ' + uri)),
  });
  return r.issues;
}

async function main() {
  let bad = 0;
  const args = process.argv.slice(3);
  for (let i = 0; i + 1 < args.length; i += 2) {
    const [file, input] = [args[i], args[i + 1]];
    const issues = await report(file);
    const known = new Set();
    if (input !== '-')
      for (const m of (await report(input)).messages)
        if (m.severity === 1) known.add(m.code + ' ' + (m.pointer || ''));
    const newWarnings = issues.messages.filter((m) => m.severity === 1 && !known.has(m.code + ' ' + (m.pointer || '')));
    console.log(`${file}: ${issues.numErrors} errors, ${issues.numWarnings} warnings (${known.size} already ` +
                `in the input, ${newWarnings.length} new), ${issues.numInfos} infos`);
    for (const m of issues.messages)
      if (m.severity === 0 || newWarnings.includes(m))
        console.log(`  ${['error', 'warning'][m.severity]} ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (issues.numErrors > 0 || newWarnings.length > 0) bad = 1;
  }
  process.exit(bad);
}
main().catch((e) => { console.error(e); process.exit(2); });
