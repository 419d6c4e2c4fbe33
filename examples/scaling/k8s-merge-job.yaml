# The merge step of k8s-indexed-job.yaml (docs/scaling.md): apply once the
# shards' Job has completed. Writes /work/out/merged/{results.json,junit.xml}
# and the report in /work/out/report.
apiVersion: batch/v1
kind: Job
metadata:
  name: crossdyn-merge
spec:
  backoffLimit: 0
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: merge
          image: crossdyn:latest
          command: ["/opt/crossdyn/examples/scaling/merge.sh", "/work/out"]
          volumeMounts:
            - {name: work, mountPath: /work}
      volumes:
        - name: work
          persistentVolumeClaim: {claimName: crossdyn-work}
