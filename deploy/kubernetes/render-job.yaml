# A replay's frames, one contiguous chunk per index: an Indexed Job whose completion index is the
# shard. The count is written twice and must agree (tests/kubernetes_recipe_test.py checks):
# completions and the /N of --shard. Each pod writes frame-NNNNN.png into the claim, the same
# names and bytes as an unsharded run; deploy/kubernetes/merge-job.yaml encodes them.
apiVersion: batch/v1
kind: Job
metadata:
  name: previs-render
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  # A pod that fails is restarted in place (restartPolicy OnFailure) and --resume makes it render
  # only the frames it had not finished; after this many restarts in all the Job fails.
  backoffLimit: 16
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: render
          image: previs:latest
          # The image's entrypoint is previs. $(JOB_COMPLETION_INDEX): the Job controller sets it,
          # 0 to completions - 1, and Kubernetes expands it in args.
          args: [replay, /opt/previs/venues/demo/show.json, --out, /frames/frames, --fps, "30", --size, 1920x1080,
                 --shard, "$(JOB_COMPLETION_INDEX)/8", --resume]
          env:
            # Without a GPU, Mesa's llvmpipe renders with this many threads: the CPUs requested,
            # not every core of the node, which the other pods there share.
            - name: LP_NUM_THREADS
              value: "2"
          resources:
            requests: {cpu: "2", memory: 1Gi}
            limits: {cpu: "2", memory: 2Gi}
          volumeMounts:
            - name: frames
              mountPath: /frames
      volumes:
        - name: frames
          persistentVolumeClaim:
            claimName: previs-frames
