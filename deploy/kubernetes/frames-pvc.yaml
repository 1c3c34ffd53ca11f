# The folder every render pod writes its frames into and the merge Job encodes from. Pods on many
# nodes write at once, so it must be ReadWriteMany: a storage class such as NFS, CephFS, Azure
# Files or EFS. A 1920x1080 frame of the demo takes about 0.5 MB as PNG: a two-hour show at 30 fps,
# some 110 GB (more for busier pictures).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: previs-frames
spec:
  accessModes: [ReadWriteMany]
  # storageClassName: nfs-client
  resources:
    requests:
      storage: 100Gi
