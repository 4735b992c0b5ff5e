# hydro/: see README.md
