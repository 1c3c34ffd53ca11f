#!/usr/bin/env python3
"""The Kubernetes recipe (deploy/kubernetes) without a cluster: the manifests' previs commands
through previs's own option checks, and the image's package list against what previs loads.

  tests/kubernetes_recipe_test.py PREVIS SOURCE_DIR   (ctest kubernetes_recipe)

The render Job's args run as `previs ARGS --check` with the completion index substituted (0 and
N - 1 must pass, N must be refused), the image's data folder mapped to the source tree and each
volume's mount to a temporary folder; the merge Job's args likewise. The two Jobs must share the
claim, the frame folder and the timeline. The Dockerfile's runtime stage must install the Debian
package of every library previs links or that libepoxy opens for Mesa's headless EGL.
"""
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

INDEX = "$(JOB_COMPLETION_INDEX)"
# Options that place the sequence in time: the merge counts its frames from them.
TIMELINE = ("--fps", "--from", "--to", "--hold")
# In debian:12 itself (apt needs them), so the Dockerfile need not name them.
BASE_PACKAGES = {"libc6", "libstdc++6", "libgcc-s1"}

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


def load(path):
    with open(path) as f:
        return yaml.safe_load(f)


def container(job):
    (only,) = job["spec"]["template"]["spec"]["containers"]
    return only


def option(args, name):
    return args[args.index(name) + 1] if name in args else None


def run_check(previs, args, where):
    result = subprocess.run([previs, *args, "--check"], capture_output=True, text=True)
    return result, f"{where}: previs {' '.join(args)} --check"


def runtime_stage(dockerfile):
    """The Dockerfile's last stage, from its FROM on."""
    text = dockerfile.read_text()
    return text[text.rindex("\nFROM ") :]


def dockerfile_runtime(dockerfile):
    """The runtime stage's PREVIS_DATA_DIR and the packages its apt-get install names."""
    runtime = runtime_stage(dockerfile)
    data_dir = re.search(r"^ENV PREVIS_DATA_DIR=(\S+)$", runtime, re.M).group(1)
    install = re.search(r"apt-get install -y --no-install-recommends((?:[^&]|&(?!&))*)", runtime).group(1)
    packages = set(re.findall(r"[a-z0-9][a-z0-9.+-]+", install.replace("\\\n", " ")))
    return data_dir, packages


def package_of(library):
    """The Debian package that installed a library file (dpkg knows /lib or /usr/lib paths)."""
    candidates = {library, os.path.realpath(library)}
    candidates |= {c.removeprefix("/usr") for c in list(candidates)} | {"/usr" + c for c in list(candidates)}
    for path in sorted(candidates):
        result = subprocess.run(["dpkg-query", "-S", path], capture_output=True, text=True)
        if result.returncode == 0:
            return result.stdout.split(":", 1)[0]
    return None


def loaded_libraries(previs):
    """The libraries previs and its OpenImageIO module beside it link (NEEDED) and those opened
    with dlopen while it starts Mesa's headless EGL (--gl-info; only Mesa's vendor, as on a node
    without a GPU), as resolved paths."""
    module = Path(previs).parent / "previs_oiio.so"
    check(module.is_file(), f"{module}: OpenImageIO's module is not beside previs")
    names = set()
    for linked in (previs, module) if module.is_file() else (previs,):
        needed = subprocess.run(["objdump", "-p", linked], capture_output=True, text=True, check=True).stdout
        names |= set(re.findall(r"^\s+NEEDED\s+(\S+)$", needed, re.M))
    env = dict(os.environ, LD_DEBUG="files", __EGL_VENDOR_LIBRARY_FILENAMES="/usr/share/glvnd/egl_vendor.d/50_mesa.json")
    trace = subprocess.run([previs, "--gl-info"], capture_output=True, text=True, env=env)
    check(trace.returncode == 0, f"previs --gl-info on Mesa's EGL failed: {trace.stdout}{trace.stderr}")
    names |= {Path(n).name for n in re.findall(r"file=(\S+) \[0\];  dynamically loaded by", trace.stderr)}
    paths = set(re.findall(r"calling init: (\S+)", trace.stderr))
    return {name: next((p for p in paths if Path(p).name == name), None) for name in names}


def main():
    previs, source = sys.argv[1], Path(sys.argv[2]).resolve()
    recipe = source / "deploy" / "kubernetes"
    render, merge, claim = (load(recipe / f) for f in ("render-job.yaml", "merge-job.yaml", "frames-pvc.yaml"))
    data_dir, packages = dockerfile_runtime(recipe / "Dockerfile")

    spec = render["spec"]
    n = spec["completions"]
    render_args, merge_args = container(render)["args"], container(merge)["args"]
    check(spec["completionMode"] == "Indexed", "render-job.yaml: completionMode is not Indexed")
    check(1 <= spec["parallelism"] <= n, f"render-job.yaml: parallelism {spec['parallelism']} is not 1 to {n}")
    check(option(render_args, "--shard") == f"{INDEX}/{n}",
          f"render-job.yaml: --shard is {option(render_args, '--shard')!r}, not {INDEX}/{n} (completions {n})")
    check("--resume" in render_args, "render-job.yaml: without --resume a restarted pod renders its chunk again")
    check(render_args[:2] == merge_args[:2], "the Jobs replay different shows")
    for name in TIMELINE:
        check(option(render_args, name) == option(merge_args, name),
              f"{name}: render {option(render_args, name)}, merge {option(merge_args, name)}")
    check(option(render_args, "--out") == option(merge_args, "--merge"), "the merge reads another folder than --out")
    check(container(render)["image"] == container(merge)["image"], "the Jobs run different images")
    check("ReadWriteMany" in claim["spec"]["accessModes"], "frames-pvc.yaml: pods on several nodes need ReadWriteMany")

    with tempfile.TemporaryDirectory() as scratch:
        # Where the pods see the image's data and their volumes, here the source tree and folders.
        places = {data_dir: str(source)}
        for job in (render, merge):
            claims = {v["name"]: v["persistentVolumeClaim"]["claimName"] for v in job["spec"]["template"]["spec"]["volumes"]}
            for mount in container(job)["volumeMounts"]:
                check(claims[mount["name"]] == claim["metadata"]["name"],
                      f"{job['metadata']['name']} mounts {claims[mount['name']]}, not the claim {claim['metadata']['name']}")
                places[mount["mountPath"]] = os.path.join(scratch, claims[mount["name"]])
        for local in places.values():
            os.makedirs(local, exist_ok=True)  # a pod's volume is there before it starts

        def here(args, index):
            out = []
            for arg in args:
                arg = arg.replace(INDEX, str(index))
                for pod_path, local in places.items():
                    if arg == pod_path or arg.startswith(pod_path + "/"):
                        arg = local + arg[len(pod_path) :]
                out.append(arg)
            return out

        for index in (0, n - 1):
            result, what = run_check(previs, here(render_args, index), f"render index {index}")
            check(result.returncode == 0, f"{what}: {result.stderr.strip()}")
        # The check is real: one past the last index is refused, naming --shard.
        result, what = run_check(previs, here(render_args, n), f"render index {n}")
        check(result.returncode != 0 and "--shard" in result.stderr, f"{what} was not refused: {result.stderr.strip()}")
        result, what = run_check(previs, here(merge_args, 0), "merge")
        check(result.returncode == 0, f"{what}: {result.stderr.strip()}")
        written = [f for f in Path(scratch).rglob("*") if f.is_file() or f not in map(Path, places.values())]
        check(not written, f"--check wrote {[str(f) for f in written]} into the volumes")

    check("ffmpeg" in packages, "Dockerfile: the runtime stage does not install ffmpeg, which the merge runs")
    check(re.search(r"^COPY --from=build \S+/previs_oiio\.so /usr/local/bin/", (recipe / "Dockerfile").read_text(), re.M),
          "Dockerfile: the runtime stage does not copy previs_oiio.so beside previs")
    # A fresh pod renders with Mesa's shader cache warm from the image's build (llvmpipe's LLVM
    # compiles were most of a shard's first frame): the runtime stage names the cache, makes its
    # folder (Mesa creates only the last component) and fills it with previs.
    runtime = runtime_stage(recipe / "Dockerfile")
    cache = re.search(r"^ENV MESA_SHADER_CACHE_DIR=(\S+)$", runtime, re.M)
    warm = cache and runtime[cache.end() :]
    check(cache and re.search(r'^RUN mkdir -p "\$MESA_SHADER_CACHE_DIR"(?:[^\n]|\\\n)*&& previs (replay|stills) ', warm, re.M),
          "Dockerfile: the runtime stage does not fill Mesa's shader cache (ENV MESA_SHADER_CACHE_DIR, then a RUN "
          "that makes it and runs previs)")
    for name, path in sorted(loaded_libraries(previs).items()):
        if path is None:
            continue  # a library previs tries and does without (Mesa's optional d3d12)
        package = package_of(path)
        check(package in packages | BASE_PACKAGES,
              f"Dockerfile: {name} ({path}) comes from {package}, which the runtime stage does not install")

    for failure in failures:
        print("kubernetes_recipe_test:", failure, file=sys.stderr)
    if not failures:
        print(f"kubernetes_recipe_test: indexes 0 and {n - 1} of {n} and the merge pass previs's checks; "
              f"the image installs what previs loads")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
