# A sharded crossdyn sweep as a Kubernetes indexed Job (docs/scaling.md).
# Pod K (JOB_COMPLETION_INDEX = K - 1) runs shard K of CROSSDYN_SHARD_COUNT
# (keep it equal to completions); every shard writes to the shared volume,
# and the merge Job below joins them once this Job completes:
#   kubectl apply -f k8s-indexed-job.yaml      # the shards
#   kubectl wait --for=condition=complete --timeout=24h job/crossdyn-shards
#   kubectl apply -f k8s-merge-job.yaml        # the merge
# The image holds crossdyn (with its plugins) and examples/scaling/; the
# suite is in the volume at /work/suite (suite.yaml and its models).
apiVersion: batch/v1
kind: Job
metadata:
  name: crossdyn-shards
spec:
  completions: 4
  parallelism: 4
  completionMode: Indexed
  backoffLimit: 2
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: crossdyn:latest
          command: ["/opt/crossdyn/examples/scaling/shard.sh", "/work/suite/suite.yaml", "/work/out", "auto"]
          env:
            - name: CROSSDYN_SHARD_COUNT   # = completions
              value: "4"
            - name: CROSSDYN_JOBS          # = the cpu request
              value: "2"
          resources:
            requests: {cpu: "2", memory: 1Gi}
          volumeMounts:
            - {name: work, mountPath: /work}
      volumes:
        - name: work
          persistentVolumeClaim: {claimName: crossdyn-work}   # ReadWriteMany
