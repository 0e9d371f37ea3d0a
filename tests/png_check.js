// png_check.js: each PNG (rsvg-convert's rendering of an SVG) is a
// picture, not a blank: its pixels have more than one distinct colour.
//
// usage: node tests/png_check.js ID FILE.png...
//
// A minimal PNG reader (8-bit greyscale, grey+alpha, RGB or RGBA, not
// interlaced: what rsvg-convert writes), with node's own zlib: no
// package needed.  One line per file in the protocol of tests/check.h,
// named ID-NAME (NAME: the file's name without .png).  Exit status 1 if
// any failed.
'use strict';
const fs = require('fs');
const path = require('path');
const zlib = require('zlib');

// The number of distinct pixel values of the PNG in buf, or a message.
function colours(buf) {
	const sig = '89504e470d0a1a0a';
	if (buf.length < 8 || buf.toString('hex', 0, 8) !== sig)
		return 'not a PNG';
	let w = 0, h = 0, depth = 0, type = -1, interlace = 0;
	const idat = [];
	for (let at = 8; at + 8 <= buf.length;) {
		const len = buf.readUInt32BE(at), kind = buf.toString('ascii', at + 4, at + 8);
		const data = buf.subarray(at + 8, at + 8 + len);
		if (kind === 'IHDR') {
			w = data.readUInt32BE(0);
			h = data.readUInt32BE(4);
			depth = data[8];
			type = data[9];
			interlace = data[12];
		} else if (kind === 'IDAT')
			idat.push(data);
		else if (kind === 'IEND')
			break;
		at += 12 + len;
	}
	const ch = { 0: 1, 2: 3, 4: 2, 6: 4 }[type];
	if (!ch || depth !== 8 || interlace)
		return 'unsupported PNG (type ' + type + ', depth ' + depth + ')';
	const raw = zlib.inflateSync(Buffer.concat(idat));
	const stride = w * ch;
	if (raw.length < h * (stride + 1))
		return 'truncated image data';
	let prev = Buffer.alloc(stride);
	const seen = new Set();
	for (let y = 0; y < h; y++) {
		const f = raw[y * (stride + 1)];
		const line = Buffer.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
		for (let i = 0; i < stride; i++) {
			const a = i >= ch ? line[i - ch] : 0, b = prev[i];
			const c = i >= ch ? prev[i - ch] : 0;
			let p;
			switch (f) {
			case 0: p = 0; break;
			case 1: p = a; break;
			case 2: p = b; break;
			case 3: p = (a + b) >> 1; break;
			case 4: {
				const q = a + b - c, pa = Math.abs(q - a);
				const pb = Math.abs(q - b), pc = Math.abs(q - c);
				p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
				break;
			}
			default: return 'bad filter ' + f + ' on row ' + y;
			}
			line[i] = (line[i] + p) & 255;
		}
		for (let x = 0; x < w && seen.size < 1000; x++)
			seen.add(line.toString('hex', x * ch, (x + 1) * ch));
		prev = line;
	}
	return seen.size;
}

const id = process.argv[2];
let failed = 0;
for (const file of process.argv.slice(3)) {
	const name = id + '-' + path.basename(file, '.png');
	let n;
	try {
		n = colours(fs.readFileSync(file));
	} catch (e) {
		n = String(e.message);
	}
	if (typeof n === 'number' && n > 1)
		console.log('ok ' + name + ' ' + file + ': not blank, ' +
		    (n >= 1000 ? '1000 or more' : n) + ' colours');
	else {
		console.log('FAIL ' + name + ' ' + file + ': ' +
		    (typeof n === 'number' ? 'blank (one colour)' : n));
		failed = 1;
	}
}
process.exit(failed);
