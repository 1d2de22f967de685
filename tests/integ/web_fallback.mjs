// Copyright (c) 2026 The LiveMail authors; ISC licence (see LICENSE).
// The browser's part of web_fallback.sh: headless Chromium without WebGL
// opens the message page, plain and with #3d, and checks that the
// photo-mode video (or its GIF) is what shows, the 3D player stays shut
// and no JavaScript error is logged. TAP lines continue from TAP_START;
// their last number goes to TAP_COUNT. Exit 0 when every check passed,
// 1 when one failed, 2 when the browser could not run.
import { done, launch, ok } from './chromium_lib.mjs';

const { BASE, TOKEN } = process.env;

const context = await launch(['--headless=new', '--disable-webgl',
	'--disable-3d-apis', '--autoplay-policy=no-user-gesture-required'],
    { viewport: { width: 700, height: 1200 } });
const page = context.pages()[0] || await context.newPage();
page.setDefaultTimeout(20000);

// One visit of the page at url: every check of the fallback.
async function visit(url, what) {
	const errors = [];
	const onError = (e) => errors.push(String(e));
	const onConsole = (m) => {
		if (m.type() === 'error' && !/^Failed to load resource/.test(m.text()))
			errors.push(m.text());
	};
	page.on('pageerror', onError);
	page.on('console', onConsole);
	await page.goto(url);
	await page.waitForLoadState('load');
	ok(await page.evaluate(() => {
		const c = document.createElement('canvas');
		return !c.getContext('webgl') && !c.getContext('experimental-webgl');
	}), `${what}: the browser has no WebGL (the test's premise)`);
	ok(await page.evaluate(() => typeof window.LmPlayer === 'object'),
	    `${what}: player.js ran`);
	// The video visibly plays: its frames decode, or its GIF shows.
	const shown = await page.waitForFunction(() => {
		const v = document.querySelector('video.lm-video');
		if (!v) {
			const g = document.querySelector('figure img[src$=".gif"]');
			return g && g.complete && g.naturalWidth > 0 ? 'gif' : false;
		}
		const r = v.getBoundingClientRect();
		if (v.hidden || r.width < 16 || r.height < 16)
			return false;
		if (v.readyState >= 2 && v.videoWidth > 0)
			return 'mp4';
		if (v.error) {
			const g = v.querySelector('img');
			return g ? 'gif' : false;
		}
		return false;
	}, null, { timeout: 15000 }).then((h) => h.jsonValue(), () => null);
	ok(shown !== null, `${what}: the photo-mode message shows (${shown})`);
	const st = await page.evaluate(() => {
		const box = document.querySelector('.lm-3d');
		const b = document.querySelector('.lm-3d-open');
		const v = document.querySelector('video.lm-video');
		return {
			box: !!box,
			button: b ? !b.hidden && b.getBoundingClientRect().width > 0 : false,
			error: box ? box.getAttribute('data-error') : null,
			canvas: !!document.querySelector('canvas'),
			video: v ? v.currentSrc || v.src : '',
		};
	});
	ok(st.box, `${what}: the page has the 3D box (div.lm-3d)`);
	ok(!st.button, `${what}: the "Turn the head" button stays hidden`);
	ok(st.error === 'no WebGL', `${what}: the box says why: ${st.error}`);
	ok(!st.canvas, `${what}: no canvas on the page`);
	ok(/\.mp4$/.test(st.video), `${what}: the video is the MP4 (${st.video})`);
	const r = await page.evaluate(() => LmPlayer.open(document.querySelector('.lm-3d'))
	    .then(() => 'opened', (e) => `refused: ${e.message}`));
	ok(r === 'refused: no WebGL', `${what}: LmPlayer.open() ${r}`);
	ok(await page.evaluate(() => {
		const v = document.querySelector('video.lm-video');
		return !v || (!v.hidden && !document.querySelector('canvas'));
	}), `${what}: the video stays after the refusal`);
	ok(errors.length === 0, `${what}: no JavaScript error`, errors.join('\n'));
	page.off('pageerror', onError);
	page.off('console', onConsole);
}

try {
	await visit(`${BASE}/m/${TOKEN}`, 'page');
	await visit(`${BASE}/m/${TOKEN}#3d`, 'page#3d');
} catch (e) {
	ok(false, `the browser's checks ran: ${String(e).split('\n')[0]}`);
}
await context.close();
done();
