import { mount } from 'svelte';
import ViewsDemo from './ViewsDemo.svelte';

const target = document.getElementById('app');
if (!target) throw new Error('views demo: #app is missing');
mount(ViewsDemo, { target });
