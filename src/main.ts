/** Entry point: the styles and the shell. Everything else lives in src/app and the scenes. */
import './styles/app.css';
import './styles/print.css';
import { startShell } from './app/shell';

const root = document.getElementById('app');
if (root) startShell(root);
addEventListener('load', () => void import('./app/pwa').then((m) => m.startPwa()), { once: true });
