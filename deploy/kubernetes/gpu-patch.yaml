# The render Job on GPU nodes (NVIDIA's device plugin and container toolkit):
#   kubectl patch --local -f render-job.yaml --patch-file gpu-patch.yaml -o yaml | kubectl apply -f -
# One GPU per pod. The toolkit mounts the driver's EGL library and its glvnd vendor file into the
# container (the image asks for them: NVIDIA_DRIVER_CAPABILITIES includes graphics), and previs
# takes the EGL device platform's first hardware device. Naming only NVIDIA's vendor file keeps
# Mesa out: a pod without the driver then fails in one line instead of rendering on llvmpipe at a
# fraction of the speed.
spec:
  template:
    spec:
      containers:
        - name: render
          env:
            - name: __EGL_VENDOR_LIBRARY_FILENAMES
              value: /usr/share/glvnd/egl_vendor.d/10_nvidia.json
          resources:
            requests: {cpu: "2", memory: 2Gi}
            limits: {cpu: "2", memory: 4Gi, nvidia.com/gpu: 1}
