// SPDX-License-Identifier: Apache-2.0
// Runs the WebAssembly Yosys of the npm package @yowasp/yosys (installed by `make deps` under
// build/tools/yosys) on the repository's files (docs/design.md §11, "Synthesis").
//
//   node synth/yosys.mjs [--in DIR]... [--out DIR] -- YOSYS_ARGS...
//
// Yosys runs in a virtual file system: every --in directory (relative to the working directory,
// the repository root) is copied into it at the same relative path, --out starts empty there, and
// every file Yosys writes under --out is copied out when it ends. The exit status is Yosys's.
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const here = path.dirname(new URL(import.meta.url).pathname);
const toolDir = process.env.EMO_YOSYS_DIR ?? path.join(here, '..', 'build', 'tools', 'yosys');
const bundle = path.join(toolDir, 'node_modules', '@yowasp', 'yosys', 'gen', 'bundle.js');

function readTree(dir) {
  const tree = {};
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const full = path.join(dir, entry.name);
    if (entry.isDirectory()) tree[entry.name] = readTree(full);
    else if (entry.isFile()) tree[entry.name] = fs.readFileSync(full);
  }
  return tree;
}

// Places `subtree` at the relative path `rel` inside `tree`.
function mount(tree, rel, subtree) {
  const parts = path.normalize(rel).split(path.sep).filter((p) => p && p !== '.');
  let node = tree;
  for (const part of parts.slice(0, -1)) node = node[part] ??= {};
  if (parts.length === 0) Object.assign(tree, subtree);
  else node[parts[parts.length - 1]] = subtree;
}

function lookup(tree, rel) {
  let node = tree;
  for (const part of path.normalize(rel).split(path.sep).filter((p) => p && p !== '.')) {
    if (node === undefined || typeof node !== 'object' || node instanceof Uint8Array) return undefined;
    node = node[part];
  }
  return node;
}

function writeTree(dir, tree) {
  fs.mkdirSync(dir, { recursive: true });
  for (const [name, data] of Object.entries(tree)) {
    const full = path.join(dir, name);
    if (typeof data === 'string' || data instanceof Uint8Array) fs.writeFileSync(full, data);
    else writeTree(full, data);
  }
}

const argv = process.argv.slice(2);
const inputs = [];
let out = null;
while (argv.length > 0 && argv[0] !== '--') {
  const opt = argv.shift();
  const value = argv.shift();
  if (value === undefined) throw new Error(`${opt} needs a value`);
  if (opt === '--in') inputs.push(value);
  else if (opt === '--out') out = value;
  else throw new Error(`unknown option ${opt}`);
}
argv.shift();

if (!fs.existsSync(bundle)) {
  console.error(`synth/yosys.mjs: ${bundle} is missing; run make deps`);
  process.exit(2);
}
const { runYosys } = await import(pathToFileURL(bundle).href);

const tree = {};
for (const dir of inputs) mount(tree, dir, readTree(dir));
if (out !== null) {
  fs.mkdirSync(out, { recursive: true });
  mount(tree, out, {});
}

const write = (stream) => (bytes) => { if (bytes !== null) stream.write(bytes); };
let files;
let status = 0;
try {
  files = await runYosys(argv, tree, {
    stdout: write(process.stdout),
    stderr: write(process.stderr),
    decodeASCII: false,
  });
} catch (e) {
  if (e.files === undefined) throw e;
  files = e.files;
  status = e.code ?? 1;
}
if (out !== null) {
  const produced = lookup(files, out);
  if (produced !== undefined) writeTree(out, produced);
}
process.exit(status);
