// Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
// Shared by the browser's parts of the Chromium tests (web_chromium,
// web_look, web_player, web_fallback; their shell side is
// chromium_lib.sh): playwright-core from the node_modules node_lib.sh
// found (LM_NODE_DIR), TAP lines numbered from TAP_START + 1 whose last
// number goes to TAP_COUNT, and Debian's Chromium started headless on a
// profile of the test's own (PROFILE) with the flags every test needs.
// Exit 0 when every check passed, 1 when one failed, 2 when the browser
// could not run at all.
import { mkdtempSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = fileURLToPath(new URL('..', import.meta.url));
const require = createRequire(join(process.env.LM_NODE_DIR || here, 'package.json'));
export const { chromium } = require('playwright-core');

const tap = { n: Number(process.env.TAP_START || 0), failed: 0 };

export function ok(cond, name, diag) {
	tap.n++;
	if (!cond)
		tap.failed++;
	console.log(`${cond ? '' : 'not '}ok ${tap.n} - ${name}`);
	if (!cond && diag !== undefined)
		for (const l of String(diag).split('\n').slice(0, 12))
			console.log(`# ${l}`);
}

export function diag(s) {
	console.log(`# ${s}`);
}

export function finish(code) {
	writeFileSync(process.env.TAP_COUNT, `${tap.n}\n`);
	process.exit(code);
}

// The end of a browser's part: 0 when every check passed, else 1.
export function done() {
	finish(tap.failed ? 1 : 0);
}

// No sandbox (tests run as root in CI), nothing fetched but what the
// page asks for: no QUIC, no first-run, no background or update traffic.
const COMMON = ['--no-sandbox', '--disable-quic', '--no-first-run',
	'--disable-background-networking', '--disable-component-update',
	'--disable-sync'];

// Chromium with the test's own flags (headless mode, GPU, WebGL,
// autoplay) before the common ones and its options (viewport, ...);
// launchPersistentContext: a fresh --user-data-dir. A browser that does
// not start is one failed check and exit 2.
export async function launch(args, options) {
	try {
		return await chromium.launchPersistentContext(
		    process.env.PROFILE || mkdtempSync('/tmp/lm-chromium-'), {
			executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
			headless: true,
			args: [...args, ...COMMON],
			timeout: 20000,
			...options,
		});
	} catch (e) {
		ok(false, `Chromium starts: ${String(e).split('\n')[0]}`);
		finish(2);
	}
	return null;
}
