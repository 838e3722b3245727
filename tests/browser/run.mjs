// One Chromium and one server for a whole suite (`make test-browser`, `make test-package`):
//   node tests/browser/run.mjs [node --test arguments]
// starts Debian's Chromium as a Playwright browser server and tools/serve.mjs on a free port,
// then runs `node --test` with the arguments given; every test file connects to that browser
// and uses that server (helpers.mjs, start(): PT_BROWSER and PT_SERVER), where each file
// launched its own Chromium and built the pages' bundles again (about 2 s a file). A file run
// alone (node --test tests/browser/x.test.mjs) still launches its own.
import { spawn } from 'node:child_process';
import { chromium } from 'playwright-core';
import { serve } from '../../tools/serve.mjs';
import { FLAGS } from './helpers.mjs';

const browser = await chromium.launchServer({ executablePath: '/usr/bin/chromium', args: FLAGS });
const { server, url } = await serve({ port: 0 });
const child = spawn(process.execPath, ['--test', ...process.argv.slice(2)], {
  stdio: 'inherit',
  env: { ...process.env, PT_BROWSER: browser.wsEndpoint(), PT_SERVER: url },
});
for (const signal of ['SIGINT', 'SIGTERM']) process.on(signal, () => child.kill(signal));
const code = await new Promise((ok) => child.on('exit', (c, signal) => ok(c ?? (signal ? 1 : 0))));
await browser.close();
await new Promise((ok) => server.close(ok));
process.exit(code);
