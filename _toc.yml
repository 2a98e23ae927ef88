# Table of contents: https://jupyterbook.org/en/stable/structure/toc.html
# In the thesis's order, with its chapter and section numbers; the pages that
# go beyond the thesis come after it, marked as the book's own.
format: jb-book
root: book/intro
parts:
  - caption: Finding your way
    chapters:
      - file: book/thesis_index
        title: Thesis index (every figure and table)
  - caption: The thesis, rebuilt
    chapters:
      - file: book/chapter2
        title: "2. Phase planes"
      - file: book/spring_selection
        title: "3.2, 4.2. Choosing the foot spring"
      - file: book/chapter3
        title: "3.3-3.6. Spectra of the separated modes"
      - file: book/damping_study
        title: "4.3. Foot damping"
      - file: book/appendix_a
        title: "A. The time step"
      - file: book/appendix_b
        title: "B. Periods from the phase plane"
  - caption: Beyond the thesis (this book's own)
    chapters:
      - file: book/beyond
        title: "Exact simulation and chaos"
      - file: book/orbits
        title: "Periodic orbits"
      - file: book/explorer
  - caption: About this book
    chapters:
      - file: book/summary
      - file: book/rerun
      - file: book/api/index
        sections:
          - file: book/api/models
          - file: book/api/solvers
          - file: book/api/analyses
          - file: book/api/spectra
          - file: book/api/measures
          - file: book/api/lyapunov
          - file: book/api/orbits
          - file: book/api/branches
          - file: book/api/maps
          - file: book/api/comparisons
          - file: book/api/verdicts
          - file: book/api/plotting
          - file: book/api/chapters
          - file: book/api/chapters_3
          - file: book/api/chapters_beyond
          - file: book/api/chapters_orbits
          - file: book/api/chapters_orbits_drops
      - file: book/exec_stats
      - file: book/references
