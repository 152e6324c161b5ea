# Which profile of workflow/config/profiles/ to run; override with --config profile=NAME.
profile: quick
