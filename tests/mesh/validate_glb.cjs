// Runs the Khronos glTF validator (npm gltf-validator) on one GLB and prints its report's
// summary; exits 1 on any error. Usage: node validate_glb.cjs <gltf-validator folder> <file.glb>
const fs = require('fs');
const validator = require(process.argv[2]);
const bytes = new Uint8Array(fs.readFileSync(process.argv[3]));
validator.validateBytes(bytes).then((report) => {
  const issues = report.issues;
  console.log(`errors ${issues.numErrors} warnings ${issues.numWarnings}`);
  for (const m of issues.messages.filter((m) => m.severity === 0)) {
    console.log(`${m.code}: ${m.message} (${m.pointer || ''})`);
  }
  // The JSON chunk follows the 12-byte header and its own 8-byte chunk header.
  const json = JSON.parse(Buffer.from(bytes.slice(20, 20 + new DataView(bytes.buffer).getUint32(12, true))).toString());
  const attributes = json.meshes[0].primitives[0].attributes;
  console.log(`vertex colours ${'COLOR_0' in attributes}`);
  process.exit(issues.numErrors === 0 ? 0 : 1);
}, (error) => {
  console.log(`validator failed: ${error}`);
  process.exit(2);
});
