// A page with only the preview section and the precision pair, for the preview's browser tests
// when the full page does not (yet) include them. Same CSP as the real page (index.html).
import { mount } from 'svelte';
import Fixture from './Fixture.svelte';

const target = document.getElementById('app');
if (!target) throw new Error('fixture: no #app element');
export default mount(Fixture, { target });
