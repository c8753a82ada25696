format: jb-book
root: chapters/01-intro
