#!/usr/bin/env node
// SPDX-License-Identifier: Apache-2.0
// Writes the cnchar stroke names of every character that hanzi-writer-data has, as JSON:
//   {"sources": {...package versions...}, "names": {"永": ["点", "横折钩", ...], ...}}
// The C++ dataset builder (`calligraphy-studio --batch dataset build`) reads this file; cnchar's
// data lives inside minified JavaScript, so asking cnchar itself is the only robust way to read it.
// Keys are sorted so the output is byte-stable.
'use strict';
const fs = require('fs');
const path = require('path');

const root = path.resolve(__dirname, '..', 'node_modules');
const cnchar = require(path.join(root, 'cnchar'));
cnchar.use(require(path.join(root, 'cnchar-order')));

const version = (pkg) => require(path.join(root, pkg, 'package.json')).version;
const dataDir = path.join(root, 'hanzi-writer-data');
const characters = fs.readdirSync(dataDir)
    .filter((file) => file.endsWith('.json') && file !== 'package.json')
    .map((file) => file.slice(0, -'.json'.length))
    .sort();

const names = {};
for (const character of characters) {
  const result = cnchar.stroke(character, 'order', 'name');
  if (Array.isArray(result) && Array.isArray(result[0]) && result[0].every((n) => typeof n === 'string')) {
    names[character] = result[0];
  }
}
const output = {
  sources: {
    'hanzi-writer-data': version('hanzi-writer-data'),
    'cnchar': version('cnchar'),
    'cnchar-order': version('cnchar-order'),
  },
  names,
};
const text = JSON.stringify(output) + '\n';
if (process.argv[2]) {
  fs.writeFileSync(process.argv[2], text);
} else {
  process.stdout.write(text);
}
