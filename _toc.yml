# Table of contents: https://jupyterbook.org/en/stable/structure/toc.html
format: jb-book
root: book/intro
parts:
  - caption: The thesis, rebuilt
    chapters:
      - file: book/chapter2
      - file: book/spring_selection
      - file: book/chapter3
      - file: book/damping_study
      - file: book/beyond
      - file: book/orbits
      - file: book/explorer
  - caption: Appendices
    chapters:
      - file: book/appendix_a
      - file: book/appendix_b
  - caption: About this book
    chapters:
      - file: book/summary
      - file: book/thesis_index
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
          - file: book/api/maps
          - file: book/api/comparisons
          - file: book/api/plotting
          - file: book/api/chapters
          - file: book/api/chapters_beyond
      - file: book/exec_stats
      - file: book/references
