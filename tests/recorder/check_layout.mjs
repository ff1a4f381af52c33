// Checks the shipped Foxglove layout (deploy/foxglove/mavstack-flight.json) against a real recording: every
// panel of the layout tree has a config and every config a place in the tree; every topic and message path
// a panel names exists in the recording's channels, resolves field by field in the channel's schema
// (parsed with @foxglove/omgidl-parser, as Foxglove does) with array indexes inside fixed lengths, ends on
// a number for plots, and has messages; the 3-D panel's topics carry schemas its renderer draws.
//
//   node check_layout.mjs LAYOUT.json FILE.mcap
// Prints one line per check and "N passed, M failed"; exits 1 on any failure.
import fs from "node:fs";
import process from "node:process";

import { McapIndexedReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { parseIDL } from "@foxglove/omgidl-parser";
import { check, finish } from "./checks.mjs";

const [layoutFile, mcapFile] = process.argv.slice(2);
if (!layoutFile || !mcapFile) {
  console.error("usage: node check_layout.mjs LAYOUT.json FILE.mcap");
  process.exit(2);
}

const layout = JSON.parse(fs.readFileSync(layoutFile, "utf8"));
const bytes = fs.readFileSync(mcapFile);
const reader = await McapIndexedReader.Initialize({
  readable: { size: async () => BigInt(bytes.length), read: async (o, n) => bytes.subarray(Number(o), Number(o + n)) },
  decompressHandlers: await loadDecompressHandlers(),
});
const channels = new Map([...reader.channelsById.values()].map((c) => [c.topic, c]));
const counts = reader.statistics.channelMessageCounts;
const definitions = new Map(); // topic -> parsed IDL
for (const [topic, ch] of channels) {
  const s = reader.schemasById.get(ch.schemaId);
  definitions.set(topic, { root: s.name, defs: parseIDL(new TextDecoder().decode(s.data)) });
}

// 1. The layout tree and the panel configs match.
const leaves = [];
(function walk(node) {
  if (typeof node === "string") leaves.push(node);
  else {
    check(["row", "column"].includes(node.direction) && node.first !== undefined && node.second !== undefined,
      "layout node has a direction and two children", JSON.stringify(Object.keys(node)));
    walk(node.first);
    walk(node.second);
  }
})(layout.layout);
const ids = Object.keys(layout.configById);
check(JSON.stringify([...leaves].sort()) === JSON.stringify([...ids].sort()), "every panel in the tree has a config and vice versa",
  `${leaves.length} in the tree, ${ids.length} configs`);
for (const kind of ["3D", "Plot", "StateTransitions", "Table", "RawMessages"]) {
  check(ids.some((id) => id.startsWith(`${kind}!`)), `the layout has a ${kind} panel`);
}

// 2. Message paths: topic (Foxglove's grammar: an id with slashes, up to the first '.'), then .field and [N].
const NUMERIC = new Set(["float64", "float32", "double", "float", "int8", "uint8", "int16", "uint16", "int32", "uint32",
  "int64", "uint64", "short", "unsigned short", "long", "unsigned long", "long long", "unsigned long long", "octet"]);
function resolve(path, wantNumber) {
  const m = /^([A-Za-z0-9_-]+(?:\/[A-Za-z0-9_-]*)*)(.*)$/.exec(path);
  if (!m) return `not a message path`;
  const [, topic, rest] = m;
  if (!channels.has(topic)) return `no channel '${topic}' in the recording`;
  if ((counts.get(channels.get(topic).id) ?? 0n) === 0n) return `'${topic}' has no messages`;
  const { root, defs } = definitions.get(topic);
  let type = root;
  let field = null; // the field last named, before its index
  let indexed = false;
  const parts = rest.match(/\.[A-Za-z_][A-Za-z0-9_]*|\[[0-9]+\]/g) ?? [];
  if (parts.join("") !== rest) return `cannot read '${rest}'`;
  for (const part of parts) {
    if (part.startsWith(".")) {
      if (field?.isArray && !indexed) return `${part}: ${field.name} is an array, index it first`;
      const def = defs.find((d) => d.name === type);
      field = def?.definitions.find((f) => f.name === part.slice(1) && !f.isConstant);
      if (!field) return `${type} has no field ${part.slice(1)}`;
      type = field.type;
      indexed = false;
    } else {
      const i = Number(part.slice(1, -1));
      if (!field?.isArray || indexed) return `${part}: not an array`;
      const length = field.arrayLengths?.[0] ?? field.arrayLength;
      if (length !== undefined && i >= length) return `${part}: ${field.name} has ${length} elements`;
      indexed = true;
    }
  }
  if (wantNumber && (!field || (field.isArray && !indexed) || !NUMERIC.has(field.type))) {
    return `does not end on a number (${field ? field.type : "the whole message"})`;
  }
  return null;
}
const THREE_D = new Set(["foxglove::FrameTransform", "foxglove::SceneUpdate", "foxglove::PosesInFrame"]);
for (const [id, config] of Object.entries(layout.configById)) {
  const paths = [];
  if (id.startsWith("3D!")) {
    for (const topic of Object.keys(config.topics ?? {})) {
      paths.push([topic, false]);
      const root = definitions.get(topic)?.root;
      check(THREE_D.has(root), `${id} ${topic}: a schema the 3-D panel draws`, root);
    }
    check(Object.keys(config.topics ?? {}).length >= 5, `${id} shows the vehicle, trajectory and reference topics`);
  }
  for (const p of config.paths ?? []) paths.push([p.value, id.startsWith("Plot!")]);
  if (config.topicPath) paths.push([config.topicPath, false]);
  check(paths.length > 0, `${id} names at least one topic or path`);
  for (const [path, wantNumber] of paths) {
    const problem = resolve(path, wantNumber);
    check(problem === null, `${id} ${path}`, problem ?? "");
  }
}
finish();
