// Types for the README example, which is plain JavaScript run by a test.
export {};
