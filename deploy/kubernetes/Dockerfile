# previs for render nodes, built from this repository on Debian 12 (from the repository's root):
#   docker build -f deploy/kubernetes/Dockerfile -t previs .
# The build stage runs ./setup.sh (Debian's packages, then the whole build); the image keeps only
# previs, the data it reads at run time and the libraries it loads (tests/kubernetes_recipe_test.py
# checks this list against what previs links and opens). Shaders are inside the binary.
FROM debian:12 AS build
WORKDIR /src/previs
COPY . .
RUN ./setup.sh && strip build/app/previs build/app/previs_oiio.so

FROM debian:12
# The libraries previs and its OpenImageIO module link; libepoxy opens libEGL, libGL and Mesa's EGL vendor and drivers
# (llvmpipe) itself; ffmpeg encodes the merge's video.
RUN apt-get update \
 && apt-get install -y --no-install-recommends \
      libopenimageio2.4 librsvg2-2 libglib2.0-0 libcairo2 libzip4 libpugixml1v5 libassimp5 libglfw3 \
      libepoxy0 libmodbus5 libstb0 libpng16-16 \
      libegl1 libgl1 libegl-mesa0 libgl1-mesa-dri \
      ffmpeg \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/previs/build/app/previs /usr/local/bin/previs
# OpenImageIO's module (JPEG and EXR frames, gobos other than PNG and SVG), which previs opens
# beside itself only when one is asked for.
COPY --from=build /src/previs/build/app/previs_oiio.so /usr/local/bin/previs_oiio.so
# What previs reads at run time besides the show: the built-in fixture types, the gobos and the
# demo, found under $PREVIS_DATA_DIR.
COPY --from=build /src/previs/lighting/profiles /opt/previs/lighting/profiles
COPY --from=build /src/previs/gobos /opt/previs/gobos
COPY --from=build /src/previs/venues /opt/previs/venues
ENV PREVIS_DATA_DIR=/opt/previs
# glibc's large allocations on transparent huge pages where the kernel gives them on request
# (madvise, the usual setting): llvmpipe zero-fills every new texture (a 1080p still's 104 MB of
# shadow maps, its targets, the gobo array), and on virtual machines each 4 KiB page fault costs
# microseconds. `previs bench --startup`: a whole render's CPU time 17 to 23 % lower (README, Benchmarks).
ENV GLIBC_TUNABLES=glibc.malloc.hugetlb=1
# Mesa's shader cache, filled here by a small replay and anti-aliased stills of the demo: llvmpipe
# compiles each program variant with LLVM when it first draws it, and a fresh container would pay
# that in its first frame (a 960x540 shard's first frame 3.8 s after the start with an empty
# cache, 0.4 to 0.7 s with this one; tests/bench/shard_first_frame.sh). Mesa keys its cache by its
# own build and the CPU's features: on nodes whose CPU differs from the build machine's it misses
# and compiles as before.
ENV MESA_SHADER_CACHE_DIR=/var/cache/previs/mesa
RUN mkdir -p "$MESA_SHADER_CACHE_DIR" \
 && previs replay /opt/previs/venues/demo/show.json --out /tmp/warm --size 320x180 --fps 2 --no-network \
 && previs stills /opt/previs/venues/demo/show.json --out /tmp/warm-stills --size 320x180 --samples 8 \
 && rm -rf /tmp/warm /tmp/warm-stills
# Headless EGL: with no GPU, Mesa's surfaceless platform (llvmpipe); on a GPU node the NVIDIA
# container toolkit mounts the driver's EGL into the container when asked for graphics, and
# previs takes that device first.
ENV NVIDIA_DRIVER_CAPABILITIES=graphics,utility
ENTRYPOINT ["previs"]
CMD ["--gl-info"]
