#!/usr/bin/env node
// Runs the Khronos glTF-Validator (the pinned npm package in this folder) on one .glb/.gltf file and
// prints one JSON line: the validator's version, the issue counts and the first messages.
//     node tests/addon/validator/validate.js FILE.glb
// Exit status: 0 when the report has no errors, 1 when it has errors, 2 when the file cannot be read
// or validated at all. The test reads the JSON, so it can tell "validated with errors" from "not run".
"use strict";
const fs = require("fs");
const path = require("path");
const validator = require("gltf-validator");

const MAX_MESSAGES = 20;

async function main(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0, // count every issue, not the first hundred
    writeTimestamp: false,
    // A .gltf may point at buffers beside it; a .glb carries its own.
    externalResourceFunction: (uri) =>
      fs.promises.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))),
  });
  const issues = report.issues;
  const summary = {
    file: file,
    validator: validator.version(),
    errors: issues.numErrors,
    warnings: issues.numWarnings,
    infos: issues.numInfos,
    hints: issues.numHints,
    codes: [...new Set(issues.messages.map((m) => m.code))],
    messages: issues.messages.slice(0, MAX_MESSAGES),
    animations: report.info ? report.info.animationCount : null,
  };
  console.log(JSON.stringify(summary));
  return issues.numErrors === 0 ? 0 : 1;
}

if (process.argv.length !== 3) {
  console.error("usage: node validate.js FILE.glb");
  process.exit(2);
}
main(process.argv[2]).then(
  (code) => process.exit(code),
  (error) => {
    console.error(`${process.argv[2]}: cannot validate: ${error}`);
    process.exit(2);
  });
