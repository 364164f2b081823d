// Fails the run at once, with what to do, when the page is not built or Chromium is missing.
import { assertBuilt } from './harness';

export default function setup(): void {
  assertBuilt();
}
