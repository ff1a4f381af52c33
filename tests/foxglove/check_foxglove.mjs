// Checks that Foxglove reads mavstack messages, with Foxglove's own libraries:
//   1. every <family>.idl in DIR parses with @foxglove/omgidl-parser (parseIDL);
//   2. every <Type>.cdr (Fast DDS payload: encapsulation header + CDR body) decodes with
//      @foxglove/omgidl-serialization's MessageReader to exactly the values in <Type>.json.
// DIR is written by foxglove_cdr_fixtures (see cdr_fixtures.cpp for the JSON conventions).
//
//   node check_foxglove.mjs DIR
// Exits 0 only if every IDL parses and every type decodes to the expected values.
import fs from "node:fs";
import path from "node:path";
import process from "node:process";

import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";

const dir = process.argv[2];
if (!dir) {
  console.error("usage: node check_foxglove.mjs FIXTURE_DIR");
  process.exit(2);
}

const ENCAPSULATION = { 0: "CDR_BE", 1: "CDR_LE", 2: "PL_CDR_BE", 3: "PL_CDR_LE", 6: "CDR2_BE", 7: "CDR2_LE" };
const show = (v) =>
  typeof v === "bigint" ? `${v}n` : Object.is(v, -0) ? "-0" : ArrayBuffer.isView(v) ? `${v.constructor.name}[${v.length}]` : JSON.stringify(v);
const isPlainObject = (v) => v !== null && typeof v === "object" && !Array.isArray(v) && !ArrayBuffer.isView(v);

// Differences between the expected JSON value and what Foxglove decoded.
// JSON conventions: 64-bit integers are decimal strings (compared as BigInt), doubles compare with Object.is
// (exact, -0 distinct from 0), enums are numbers, typed arrays compare as arrays.
function compare(expected, actual, where, diffs) {
  if (ArrayBuffer.isView(actual)) actual = Array.from(actual);
  if (Array.isArray(expected)) {
    if (!Array.isArray(actual)) {
      diffs.push(`${where}: expected an array of ${expected.length}, got ${show(actual)}`);
      return;
    }
    if (actual.length !== expected.length) {
      diffs.push(`${where}: expected ${expected.length} elements, got ${actual.length}`);
    }
    for (let i = 0; i < Math.min(expected.length, actual.length); i++) compare(expected[i], actual[i], `${where}[${i}]`, diffs);
  } else if (isPlainObject(expected)) {
    if (!isPlainObject(actual)) {
      diffs.push(`${where}: expected a struct, got ${show(actual)}`);
      return;
    }
    for (const key of Object.keys(expected)) {
      const sub = where ? `${where}.${key}` : key;
      if (!(key in actual)) diffs.push(`${sub}: missing in the decoded message`);
      else compare(expected[key], actual[key], sub, diffs);
    }
    for (const key of Object.keys(actual)) {
      if (!(key in expected)) diffs.push(`${where ? `${where}.` : ""}${key}: decoded but not in the fixture's JSON (field not filled?)`);
    }
  } else if (typeof expected === "string" && typeof actual === "bigint") {
    if (!/^-?[0-9]+$/.test(expected) || BigInt(expected) !== actual) {
      diffs.push(`${where}: expected ${expected}n, got ${show(actual)}`);
    }
  } else if (typeof expected !== typeof actual || !Object.is(expected, actual)) {
    diffs.push(`${where}: expected ${show(expected)}, got ${show(actual)}`);
  }
}

// A fixture is worthless where it leaves a field at its default: flag zero/false/empty scalars,
// all-default fixed arrays, boolean arrays without both values, and empty sequences.
function trivialFields(value, where, out) {
  if (Array.isArray(value)) {
    if (value.length === 0) out.push(`${where}: empty`);
    if (value.length > 0 && value.every((e) => !isPlainObject(e) && !Array.isArray(e))) {
      if (value.every((e) => Object.is(e, 0) || e === "" || e === "0" || e === false)) out.push(`${where}: all default`);
      if (typeof value[0] === "boolean" && !(value.includes(true) && value.includes(false))) {
        out.push(`${where}: boolean array without both true and false`);
      }
    } else {
      value.forEach((e, i) => trivialFields(e, `${where}[${i}]`, out));
    }
  } else if (isPlainObject(value)) {
    for (const [key, v] of Object.entries(value)) trivialFields(v, where ? `${where}.${key}` : key, out);
  } else if (Object.is(value, 0) || value === "" || value === "0" || value === false) {
    out.push(`${where}: default value ${JSON.stringify(value)}`);
  }
}

let failed = 0;
let passed = 0;

// 1. Every IDL family parses.
const definitions = new Map();
const idlFiles = fs.readdirSync(dir).filter((f) => f.endsWith(".idl")).sort();
if (idlFiles.length === 0) {
  console.error(`FAIL no .idl files in ${dir}`);
  process.exit(1);
}
for (const file of idlFiles) {
  const family = path.basename(file, ".idl");
  try {
    const defs = parseIDL(fs.readFileSync(path.join(dir, file), "utf8"));
    definitions.set(family, defs);
    const structs = defs.filter((d) => d.aggregatedKind === "struct").length;
    console.log(`IDL  ${family}.idl: parsed, ${defs.length} definitions (${structs} structs)`);
  } catch (err) {
    failed++;
    console.log(`FAIL IDL ${family}.idl does not parse with @foxglove/omgidl-parser:\n  ${String(err.message ?? err).replace(/\n/g, "\n  ")}`);
  }
}

// 2. Every topic type decodes to the expected values.
const manifest = JSON.parse(fs.readFileSync(path.join(dir, "manifest.json"), "utf8"));
if (!Array.isArray(manifest) || manifest.length === 0) {
  console.error(`FAIL ${dir}/manifest.json lists no types`);
  process.exit(1);
}
for (const { type, family } of manifest) {
  const short = type.slice(type.lastIndexOf(":") + 1);
  const problems = [];
  try {
    const defs = definitions.get(family);
    if (!defs) throw new Error(`no parsed definitions for family '${family}' (${family}.idl missing or not parsed)`);
    const bytes = fs.readFileSync(path.join(dir, `${short}.cdr`));
    const expected = JSON.parse(fs.readFileSync(path.join(dir, `${short}.json`), "utf8"));
    const trivial = [];
    trivialFields(expected, "", trivial);
    for (const t of trivial) problems.push(`fixture leaves a field trivial: ${t}`);

    const kind = bytes.length >= 2 ? (bytes[0] << 8) | bytes[1] : -1;
    const reader = new MessageReader(type, defs);
    const decoded = reader.readMessage(bytes);
    compare(expected, decoded, "", problems);
    if (problems.length === 0) {
      passed++;
      console.log(`PASS ${type}: ${bytes.length} bytes, ${ENCAPSULATION[kind] ?? `encapsulation 0x${kind.toString(16)}`}`);
      continue;
    }
  } catch (err) {
    problems.push(`error: ${err.message ?? err}`);
  }
  failed++;
  console.log(`FAIL ${type} (${short}.cdr vs ${short}.json):`);
  for (const p of problems.slice(0, 50)) console.log(`  ${p}`);
  if (problems.length > 50) console.log(`  ... and ${problems.length - 50} more`);
}

console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
