# Build: the engines, rebuilt when a source of theirs changes (so their runs are redone).
def engine_sources(engine):
    part = {"granular-md": "md", "granular-continuum": "continuum"}[engine]
    files = ["CMakeLists.txt"] + glob("cmake/*") + glob("engines/common/*")
    files += glob(f"engines/{part}/**/*", recursive=True)
    # Only what the compiler reads: editing an engine's README reruns nothing.
    return sorted(f for f in files if Path(f).is_file() and Path(f).suffix in (".cpp", ".hpp", ".txt", ".cmake"))


rule build_engine:
    input:
        lambda wc: engine_sources(wc.engine),
    output:
        "build/bin/{engine}",
    wildcard_constraints:
        engine="granular-md|granular-continuum",
    log:
        "build/logs/{engine}.log",
    threads: workflow.cores
    # (flock: both engines share build/, and a cluster's local jobs are not bound by the cores as here)
    shell:
        "mkdir -p build && flock build/.cmake.lock sh -c '"
        "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
        "cmake --build build --target {wildcards.engine} -j {threads}' > {log} 2>&1 && touch {output}"
