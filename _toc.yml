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
