// Runs the Khronos glTF-Validator on each file given and prints one JSON object:
//   {"validator": "2.0.0-dev.3.10", "files": [{"file", "errors", "warnings", "infos", "hints",
//     "issues": [{"code", "severity", "message", "pointer"}]}]}
// severity is the validator's: 0 error, 1 warning, 2 info, 3 hint. Every issue is listed (no cap).
// Usage: node validate.mjs FILE...   Exit 0 when every file was validated (whatever it reported),
// 2 on a usage or I/O error.
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate.mjs FILE...');
  process.exit(2);
}

const out = { validator: validator.version(), files: [] };
for (const file of files) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const dir = path.dirname(file);
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0, // 0: no limit
    // mrmesh embeds every buffer; an external one would be read beside the file.
    externalResourceFunction: (uri) =>
      Promise.resolve(new Uint8Array(fs.readFileSync(path.join(dir, decodeURIComponent(uri))))),
  });
  const n = report.issues;
  out.files.push({
    file,
    errors: n.numErrors,
    warnings: n.numWarnings,
    infos: n.numInfos,
    hints: n.numHints,
    issues: n.messages.map((m) => ({ code: m.code, severity: m.severity, message: m.message, pointer: m.pointer ?? '' })),
  });
}
process.stdout.write(JSON.stringify(out, null, 1) + '\n');
