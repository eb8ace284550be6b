// `npm start`: build the app, then serve it on localhost and print the URL. PORT picks the port.
import { build, preview } from 'vite';

const port = Number(process.env.PORT ?? 5173);
if (!Number.isInteger(port) || port < 1 || port > 65535) {
  console.error(`icg: PORT must be a whole number from 1 to 65535, not "${process.env.PORT}"`);
  process.exit(1);
}
await build({ logLevel: 'warn' });
const server = await preview({ preview: { port, strictPort: true, host: '127.0.0.1' } });
console.log(`ICG Lab is running at http://127.0.0.1:${port}/  (Ctrl+C stops it)`);
process.on('SIGINT', () => server.httpServer.close(() => process.exit(0)));
