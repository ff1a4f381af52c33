// Checks a `mav record` file with Foxglove's own libraries: @mcap/core reads it (indexed reader through the
// summary for a cleanly closed file, stream reader otherwise) with @mcap/support's decompressors (zstd,
// lz4: what Foxglove itself loads), @foxglove/omgidl-parser parses every channel's schema and
// @foxglove/omgidl-serialization decodes every message with that schema alone.
//
//   node check_mcap.mjs FILE.mcap [--mode indexed|stream|truncated] [--expect a,b] [--catalog FILE]
//                       [--total N] [--seq topic[:field],...] [--compression none|lz4|zstd] [--scene]
//   --mode indexed    (default) summary, statistics, chunk indexes must be there; messages via the indexes;
//                     the stream reader must also read the whole file to its end.
//   --mode truncated  a file cut by kill -9: no summary needed; the stream reader reads up to the cut.
//   --expect          topic keys (topic "mavstack/<key>") that must have messages
//   --catalog FILE    `mav topics --json`: one channel per topic of the catalog, schema name = its type
//   --total N         the recorder's own count of recorded DDS samples: the file must hold exactly these
//                     (derived channels, those with metadata derived_from, apart)
//   --compression C   every chunk must be compressed with C (default zstd; none: uncompressed)
//   --scene           the derived channels (mavstack/scene/...) are there with Foxglove's schema names and
//                     carry the recorded values: tf/truth = ground_truth, tf/estimate = vehicle_state,
//                     reference = controller_reference at the same stamps, 50 Hz by stamp; one trajectory
//                     scene and one poses message per trajectory
//   --seq             topics on which header.seq must strictly increase, per writer; a writer is told apart
//                     by `field` of the message (e.g. status:pid: one status writer per process), else by
//                     order: a seq back to 1 is a new writer (the file does not name writers)
// Prints one line per check and "N passed, M failed"; exits 1 on any failure.
import fs from "node:fs";
import process from "node:process";

import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { loadDecompressHandlers } from "@mcap/support";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { check, finish } from "./checks.mjs";

const decompressHandlers = await loadDecompressHandlers();

const args = process.argv.slice(2);
const file = args.shift();
const opt = { mode: "indexed", expect: [], seq: [], catalog: null, compression: "zstd", scene: false };
while (args.length) {
  const a = args.shift();
  if (a === "--mode") opt.mode = args.shift();
  else if (a === "--expect") opt.expect = args.shift().split(",").filter(Boolean);
  else if (a === "--seq") opt.seq = args.shift().split(",").filter(Boolean);
  else if (a === "--catalog") opt.catalog = JSON.parse(fs.readFileSync(args.shift(), "utf8"));
  else if (a === "--total") opt.total = Number(args.shift());
  else if (a === "--compression") opt.compression = args.shift();
  else if (a === "--scene") opt.scene = true;
  else {
    console.error(`unknown argument ${a}`);
    process.exit(2);
  }
}
if (!file || !["indexed", "stream", "truncated"].includes(opt.mode)) {
  console.error("usage: node check_mcap.mjs FILE.mcap [--mode indexed|stream|truncated] [--expect a,b] [--seq t[:field]] [--catalog topics.json]");
  process.exit(2);
}


const bytes = fs.readFileSync(file);
const channels = new Map(); // id -> channel
const schemas = new Map(); // id -> schema
const messages = []; // {channelId, sequence, logTime, publishTime, data}
const chunkCompressions = new Set(); // as the stream reader met them
const mcapCompression = opt.compression === "none" ? "" : opt.compression;

// 1. The stream reader: every file, whatever its state. Chunks' CRCs are validated.
{
  const reader = new McapStreamReader({ validateCrcs: true, decompressHandlers });
  reader.append(bytes);
  let error = null;
  let records = 0;
  try {
    for (let r; (r = reader.nextRecord()); ) {
      records++;
      if (r.type === "Schema") schemas.set(r.id, r);
      else if (r.type === "Channel") channels.set(r.id, r);
      else if (r.type === "Message") messages.push(r);
    }
  } catch (err) {
    error = err;
  }
  check(error === null, "stream reader reads without error", error ? String(error.message ?? error) : `${records} records`);
  if (opt.mode === "truncated") {
    check(!reader.done(), "stream reader: file ends early (no footer), as after kill -9");
  } else {
    check(reader.done(), "stream reader reaches the end magic");
  }
}

// The stream reader decompresses chunks without showing them: their compression from the records themselves
// (opcode, uint64 length; a Chunk's compression string after its times, size and CRC).
for (let p = 8; p + 9 <= bytes.length;) {
  const op = bytes[p];
  const len = Number(bytes.readBigUInt64LE(p + 1));
  if (p + 9 + len > bytes.length) break; // cut by kill -9
  if (op === 0x06) {
    const n = bytes.readUInt32LE(p + 9 + 28);
    chunkCompressions.add(bytes.subarray(p + 9 + 32, p + 9 + 32 + n).toString());
  }
  p += 9 + len;
}
check(chunkCompressions.size > 0 && [...chunkCompressions].every((c) => c === mcapCompression),
  `every complete chunk ${opt.compression}`, [...chunkCompressions].map((c) => c || "none").join(", "));

// 2. The indexed reader: summary, statistics, chunk indexes, messages through the message indexes.
if (opt.mode === "indexed") {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  try {
    const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
    check(reader.header.profile === "", "header profile is empty", JSON.stringify(reader.header.profile));
    check(reader.statistics !== undefined, "summary has statistics");
    check(reader.chunkIndexes.length > 0, "summary has chunk indexes", `${reader.chunkIndexes.length} chunks`);
    check(reader.chunkIndexes.every((c) => c.compression === mcapCompression), `chunk indexes: every chunk ${opt.compression}`,
      [...new Set(reader.chunkIndexes.map((c) => c.compression || "none"))].join(", "));
    const stored = reader.chunkIndexes.reduce((a, c) => a + c.compressedSize, 0n);
    const raw = reader.chunkIndexes.reduce((a, c) => a + c.uncompressedSize, 0n);
    console.log(`info chunks: ${stored} bytes stored, ${raw} uncompressed (${(Number(stored) / Number(raw) * 100).toFixed(1)} %)`);
    check(reader.summaryOffsetsByOpcode.size >= 4, "summary offsets for schemas, channels, statistics, chunk indexes",
      `${reader.summaryOffsetsByOpcode.size} groups`);
    check(reader.channelsById.size === channels.size, "summary lists the channels of the data section",
      `${reader.channelsById.size} vs ${channels.size}`);
    let indexed = 0;
    for await (const m of reader.readMessages({ validateCrcs: true })) {
      void m;
      indexed++;
    }
    check(indexed === messages.length, "indexed reader yields every message the stream reader read", `${indexed} vs ${messages.length}`);
    const stats = reader.statistics;
    if (stats) {
      check(stats.messageCount === BigInt(messages.length), "statistics message count", `${stats.messageCount}`);
      let sameCounts = true;
      const perChannel = new Map();
      for (const m of messages) perChannel.set(m.channelId, (perChannel.get(m.channelId) ?? 0n) + 1n);
      for (const [id, n] of stats.channelMessageCounts) if (perChannel.get(id) !== n) sameCounts = false;
      check(sameCounts, "statistics per-channel counts match the messages");
    }
  } catch (err) {
    check(false, "indexed reader opens the file", String(err.message ?? err));
  }
}

// 3. Channels and schemas. Derived channels (metadata derived_from) are not DDS topics of the catalog.
const isDerived = (ch) => ch.metadata.has("derived_from");
const topicsSeen = [...channels.values()].filter((c) => !isDerived(c)).map((c) => c.topic).sort();
console.log(`channels: ${topicsSeen.join(", ")}`);
console.log(`derived channels: ${[...channels.values()].filter(isDerived).map((c) => c.topic).sort().join(", ")}`);
if (opt.catalog) {
  const want = opt.catalog.map((t) => t.dds_name).sort();
  check(JSON.stringify(want) === JSON.stringify(topicsSeen), "one channel per topic of the catalog",
    `${topicsSeen.length} channels, catalog has ${want.length}`);
  for (const t of opt.catalog) {
    const ch = [...channels.values()].find((c) => c.topic === t.dds_name);
    const s = ch && schemas.get(ch.schemaId);
    if (ch) check(s?.name === t.type, `${t.dds_name}: schema name is the topic type`, s?.name);
  }
}
const readers = new Map(); // channel id -> MessageReader
for (const ch of channels.values()) {
  const s = schemas.get(ch.schemaId);
  let ok = !!s && s.encoding === "omgidl" && ch.messageEncoding === "cdr" && /^[A-Za-z_]\w*(::[A-Za-z_]\w*)+$/.test(s.name);
  check(ok, `${ch.topic}: schema encoding omgidl, message encoding cdr, '::' type name`,
    s ? `${s.name} (${s.encoding}), ${ch.messageEncoding}` : "no schema");
  if (!s) continue;
  try {
    readers.set(ch.id, new MessageReader(s.name, parseIDL(new TextDecoder().decode(s.data))));
  } catch (err) {
    check(false, `${ch.topic}: schema parses with @foxglove/omgidl-parser`, String(err.message ?? err));
  }
}

// 4. Every message decodes with its schema alone.
const counts = new Map();
const decodeErrors = new Map();
const decodedByTopic = new Map(); // topic -> [decoded message], for the scene checks
const keepDecoded = new Set(["mavstack/ground_truth", "mavstack/vehicle_state", "mavstack/controller_reference",
  "mavstack/trajectory"]);
const seqState = new Map(); // topic|writer -> last seq
const seqProblems = new Map();
const seqRange = new Map(); // topic -> {first, last, n}
const restarts = new Map(); // topic|writer -> writers that took over with seq 1
const seqTopics = new Map(opt.seq.map((s) => { const [t, f] = s.split(":"); return [`mavstack/${t}`, f ?? null]; }));
let badHeader = 0;
for (const m of messages) {
  const ch = channels.get(m.channelId);
  counts.set(ch.topic, (counts.get(ch.topic) ?? 0) + 1);
  const reader = readers.get(m.channelId);
  if (!reader) continue;
  let msg;
  try {
    msg = reader.readMessage(m.data);
  } catch (err) {
    decodeErrors.set(ch.topic, (decodeErrors.get(ch.topic) ?? 0) + 1);
    if (decodeErrors.get(ch.topic) === 1) console.log(`  decode error on ${ch.topic}: ${err.message ?? err}`);
    continue;
  }
  if (m.data[0] !== 0 || m.data[1] !== 1) badHeader++;
  if (opt.scene && (keepDecoded.has(ch.topic) || isDerived(ch))) {
    if (!decodedByTopic.has(ch.topic)) decodedByTopic.set(ch.topic, []);
    decodedByTopic.get(ch.topic).push(msg);
  }
  if (ch.topic !== "mavstack/status" && msg.header) {
    const r = seqRange.get(ch.topic) ?? { first: msg.header.seq, last: msg.header.seq, n: 0 };
    if (msg.header.seq < r.first) r.first = msg.header.seq;
    if (msg.header.seq > r.last) r.last = msg.header.seq;
    r.n++;
    seqRange.set(ch.topic, r);
  } // CDR_LE encapsulation as Fast DDS writes it
  if (seqTopics.has(ch.topic)) {
    const field = seqTopics.get(ch.topic);
    const key = `${ch.topic}|${field ? msg[field] : ""}`;
    const seq = msg.header.seq;
    const last = seqState.get(key);
    if (last !== undefined && !(seq > last)) {
      // seq starts at 1 for every writer: a fall back to 1 is a new writer (a restarted process), not a gap.
      if (seq === 1n) restarts.set(key, (restarts.get(key) ?? 0) + 1);
      else seqProblems.set(key, (seqProblems.get(key) ?? 0) + 1);
    }
    seqState.set(key, seq);
  }
}
// Information, not a check: samples the writers published inside the recorded window (header.seq range)
// against samples recorded, per single-writer topic.
for (const [topic, r] of seqRange) {
  const published = Number(r.last - r.first) + 1;
  console.log(`info ${topic}: seq ${r.first}..${r.last}: ${published} published in the window, ${r.n} recorded, ` +
    `loss ${(100 * (1 - r.n / published)).toFixed(3)} %`);
}
for (const ch of [...channels.values()].sort((a, b) => a.id - b.id)) {
  const n = counts.get(ch.topic) ?? 0;
  const e = decodeErrors.get(ch.topic) ?? 0;
  check(e === 0, `${ch.topic}: ${n} messages decode with the schema alone`, e ? `${e} decode errors` : "");
}
check(badHeader === 0, "every message starts with the CDR_LE encapsulation header 00 01", `${badHeader} without`);
if (opt.total !== undefined) {
  const samples = messages.filter((m) => !isDerived(channels.get(m.channelId))).length;
  check(samples === opt.total, "the file holds every sample the recorder counted", `${samples} vs ${opt.total}`);
}

// 5. The derived channels Foxglove's 3-D panel draws, decoded by Foxglove's reader, against the samples.
if (opt.scene) {
  const want = {
    "mavstack/scene/tf/truth": "foxglove::FrameTransform", "mavstack/scene/tf/estimate": "foxglove::FrameTransform",
    "mavstack/scene/reference": "foxglove::SceneUpdate", "mavstack/scene/trajectory": "foxglove::SceneUpdate",
    "mavstack/scene/trajectory_poses": "foxglove::PosesInFrame", "mavstack/scene/vehicle": "foxglove::SceneUpdate",
    "mavstack/scene/tracking_error": "mavstack::scene::ErrorVector",
    "mavstack/scene/estimator_error": "mavstack::scene::ErrorVector",
  };
  for (const [topic, schema] of Object.entries(want)) {
    const ch = [...channels.values()].find((c) => c.topic === topic);
    const s = ch && schemas.get(ch.schemaId);
    check(s?.name === schema && s?.encoding === "omgidl" && ch.messageEncoding === "cdr" && (counts.get(topic) ?? 0) > 0,
      `${topic}: ${schema} (omgidl, cdr) with messages`, `${s?.name}, ${counts.get(topic) ?? 0} messages`);
  }
  const ns = (t) => BigInt(t.sec) * 1000000000n + BigInt(t.nsec);
  const byStamp = (topic) => new Map((decodedByTopic.get(topic) ?? []).map((m) => [m.header.stamp_ns, m]));
  const sameStamp = (derivedTopic, sourceTopic, value, expected) => {
    const source = byStamp(sourceTopic);
    let n = 0, bad = 0, missing = 0;
    for (const m of decodedByTopic.get(derivedTopic) ?? []) {
      const s = source.get(value.stamp(m));
      if (!s) { missing++; continue; }
      n++;
      const a = value.get(m), b = expected(s);
      if (a.some((v, i) => v !== b[i])) bad++;
    }
    check(n > 0 && bad === 0 && missing === 0, `${derivedTopic}: values equal ${sourceTopic} at the same stamps`,
      `${n} compared, ${bad} differ, ${missing} without a recorded source sample`);
    // 50 Hz by stamp: one message per 20 ms window of the source's stamps.
    const windows = new Set([...source.keys()].map((t) => t / 20000000n));
    check((decodedByTopic.get(derivedTopic) ?? []).length === windows.size, `${derivedTopic}: one message per 20 ms of stamps`,
      `${(decodedByTopic.get(derivedTopic) ?? []).length} messages, ${windows.size} windows`);
  };
  const tf = {
    stamp: (m) => ns(m.timestamp),
    get: (m) => [m.translation.x, m.translation.y, m.translation.z, m.rotation.w, m.rotation.x, m.rotation.y, m.rotation.z],
  };
  sameStamp("mavstack/scene/tf/truth", "mavstack/ground_truth", tf, (s) => [...s.p_W, ...s.q_WB]);
  sameStamp("mavstack/scene/tf/estimate", "mavstack/vehicle_state", tf, (s) => [...s.p_W, ...s.q_WB]);
  const frames = new Set((decodedByTopic.get("mavstack/scene/tf/truth") ?? []).map((m) => `${m.parent_frame_id}->${m.child_frame_id}`));
  check(frames.size === 1 && frames.has("world->vehicle"), "tf/truth: world -> vehicle", [...frames].join(", "));
  sameStamp("mavstack/scene/reference", "mavstack/controller_reference",
    { stamp: (m) => ns(m.entities[0].timestamp), get: (m) => { const p = m.entities[0].spheres[0].pose.position; return [p.x, p.y, p.z]; } },
    (s) => [...s.p_ref_W]);
  // Error channels: the difference of the two topics' samples of their stamp (exactly, as doubles).
  const truthAt = byStamp("mavstack/ground_truth");
  const pairs = [
    ["mavstack/scene/tracking_error", byStamp("mavstack/controller_reference"),
      (g, r) => g.p_W.map((v, i) => v - r.p_ref_W[i]), () => [0, 0, 0]],
    ["mavstack/scene/estimator_error", byStamp("mavstack/vehicle_state"),
      (g, v) => v.p_W.map((x, i) => x - g.p_W[i]), (g, v) => [0, 1, 2].map((i) => 3 * Math.sqrt(v.covariance_diag[i]))],
  ];
  for (const [topic, other, error, bound] of pairs) {
    let n = 0, bad = 0;
    for (const m of decodedByTopic.get(topic) ?? []) {
      const g = truthAt.get(m.stamp_ns), o = other.get(m.stamp_ns);
      if (!g || !o) { bad++; continue; }
      n++;
      const e = error(g, o), b = bound(g, o);
      if ([...m.error_W].some((v, i) => v !== e[i]) || [...m.bound_W].some((v, i) => v !== b[i])) bad++;
    }
    check(n > 0 && bad === 0, `${topic}: error and bound from the two samples of its stamp`, `${n} compared, ${bad} differ`);
  }
  const trajectories = decodedByTopic.get("mavstack/trajectory") ?? [];
  const scenes = decodedByTopic.get("mavstack/scene/trajectory") ?? [];
  const poses = decodedByTopic.get("mavstack/scene/trajectory_poses") ?? [];
  check(trajectories.length > 0 && scenes.length === trajectories.length && poses.length === trajectories.length,
    "one trajectory scene and one poses message per recorded trajectory",
    `${trajectories.length} trajectories, ${scenes.length} scenes, ${poses.length} poses`);
  let badLine = 0;
  scenes.forEach((u, i) => {
    const e = u.entities[0];
    const t = trajectories[i];
    const c0 = t?.segments?.[0];
    const first = e?.lines?.[0]?.points?.[0];
    // The line starts at the trajectory's start: segment 0's constant coefficients.
    if (!c0 || !first || first.x !== c0.coeff_x[0] || first.y !== c0.coeff_y[0] || first.z !== c0.coeff_z[0] ||
        e.spheres.length !== t.segments.length + 1) badLine++;
  });
  check(scenes.length > 0 && badLine === 0, "trajectory scenes start at their trajectory's start, one waypoint per joint",
    `${badLine} of ${scenes.length} differ`);
}
for (const key of opt.expect) {
  const n = counts.get(`mavstack/${key}`) ?? 0;
  check(n > 0, `mavstack/${key} has messages`, `${n}`);
}
for (const [topic] of seqTopics) {
  const writers = [...seqState.keys()].filter((k) => k.startsWith(`${topic}|`));
  const bad = writers.reduce((acc, k) => acc + (seqProblems.get(k) ?? 0), 0);
  const successors = writers.reduce((acc, k) => acc + (restarts.get(k) ?? 0), 0);
  // A topic without messages passes here; --expect is what demands messages.
  const key = topic.slice("mavstack/".length);
  check((writers.length > 0 || !opt.expect.includes(key)) && bad === 0, `${topic}: header.seq strictly increasing per writer`,
    `${writers.length + successors} writers (${successors} restarted at seq 1), ${bad} non-increasing`);
}

finish();
