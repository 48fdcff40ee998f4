/** Entry point: the styles and the shell. Everything else lives in src/app and the scenes. */
import './styles/app.css';
import './styles/print.css';
import { startShell } from './app/shell';

const root = document.getElementById('app');
if (root) startShell(root);
new PerformanceObserver((list, obs) => {
  if (!list.getEntries().some((e) => e.name.startsWith('qlab-ready'))) return;
  obs.disconnect();
  setTimeout(() => void import('./app/pwa').then((m) => m.startPwa()), 2000);
}).observe({ type: 'mark' });
