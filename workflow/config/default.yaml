# Which profile of workflow/config/profiles/ to run; override with --config profile=NAME.
profile: paper
# Where outputs go: <results>/<profile>/ (tests point this at a scratch directory).
results: results
