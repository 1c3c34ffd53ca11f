# Encodes every render pod's frames into one video, once the render Job is complete (apply it
# after `kubectl wait --for=condition=complete job/previs-render`). previs checks that every frame
# of the sequence is there before ffmpeg sees any, and renders nothing; the timeline options
# (show, --fps, --from, --to, --hold) must be the render Job's.
apiVersion: batch/v1
kind: Job
metadata:
  name: previs-merge
spec:
  backoffLimit: 2
  template:
    spec:
      restartPolicy: OnFailure
      containers:
        - name: merge
          image: previs:latest
          args: [replay, /opt/previs/venues/demo/show.json, --merge, /frames/frames, --video, /frames/replay.mp4,
                 --fps, "30"]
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
