// katex_check.js: every math block of raycalc --latex outputs, typeset
// by KaTeX with throwOnError (and strict: a construct KaTeX only warns
// about fails too).
//
// usage: node tests/katex_check.js KATEX_DIR ID FILE...
//
// KATEX_DIR holds node_modules/katex (tests/run.sh installs it there
// with npm).  A math block is each \begin{align*} ... \end{align*} of a
// file, passed to katex.renderToString whole.  One line per file, in
// the protocol of tests/check.h, named ID-NAME (NAME: the file's name
// without .tex): "ok ID-NAME FILE: N blocks" or "FAIL ID-NAME FILE:
// block K: message"; a file with no block fails.  Exit status 1 if any
// failed.
'use strict';
const fs = require('fs');
const path = require('path');

const dir = process.argv[2];
const id = process.argv[3];
const katex = require(path.resolve(dir, 'node_modules', 'katex'));
let failed = 0;

for (const file of process.argv.slice(4)) {
	const name = id + '-' + path.basename(file, '.tex');
	const src = fs.readFileSync(file, 'utf8');
	const blocks = src.match(/\\begin\{align\*\}[\s\S]*?\\end\{align\*\}/g) || [];
	let why = blocks.length === 0 ? 'no align* block' : '';
	blocks.forEach((b, k) => {
		if (why)
			return;
		try {
			katex.renderToString(b, {
				displayMode: true, throwOnError: true, strict: 'error',
			});
		} catch (e) {
			why = 'block ' + (k + 1) + ': ' + String(e.message).split('\n')[0];
		}
	});
	if (why) {
		console.log('FAIL ' + name + ' ' + file + ': ' + why);
		failed = 1;
	} else
		console.log('ok ' + name + ' ' + file + ': ' + blocks.length +
		    ' align* blocks typeset by KaTeX');
}
process.exit(failed);
