format: jb-book
root: chapters/01-intro
parts:
  - caption: Lagrangian mechanics
    chapters:
      - file: chapters/02-lagrange-equations
      - file: chapters/03-least-action
      - file: chapters/04-euler-lagrange
      - file: chapters/05-noether
  - caption: Rigid bodies
    chapters:
      - file: chapters/06-rigid-bodies
      - file: chapters/07-euler-equations
      - file: chapters/08-polhodes-stability
  - caption: The T-handle
    chapters:
      - file: chapters/09-thandle-inertia
      - file: chapters/10-thandle-geometry
      - file: chapters/11-thandle-flip
      - file: chapters/12-explorer
  - caption: Appendices
    chapters:
      - file: chapters/appendix-errata
      - file: chapters/appendix-glossary
      - file: chapters/appendix-references
