name: [
  - {{{
