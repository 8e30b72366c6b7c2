# A sharded classify as a Kubernetes Indexed Job: pod k runs shard k (docs/large-imagery.md, "Sharded runs").
# completions = the number of shards: samples/shards/shard.sh count IMAGE OUT CELLS (6 for the
# Haiti sample in windows of 32 x 32 cells). The container image holds heatcover, GDAL and
# python3 with this repository at /opt/heatcover; the outputs go to a shared volume, and the
# mosaic is made when the Job completes:
#   kubectl apply -f samples/shards/k8s-job.yaml
#   kubectl wait --for=condition=complete job/heatcover-shards --timeout=2h
#   gdalbuildvrt -overwrite /data/out/heat.vrt /data/out/shards/heat-*.tif   # on the volume
apiVersion: batch/v1
kind: Job
metadata:
  name: heatcover-shards
spec:
  completionMode: Indexed
  completions: 6
  parallelism: 6
  backoffLimit: 6
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: shard
          image: registry.example.org/heatcover:latest
          command: ["/bin/sh", "-c"]
          # JOB_COMPLETION_INDEX is set by Kubernetes in every pod of an Indexed Job.
          args:
            - >-
              exec /opt/heatcover/samples/shards/shard.sh "$JOB_COMPLETION_INDEX"
              /vsis3/my-open-data-bucket/haiti/rgbn.tif /data/out/shards 32
              --model /data/haiti.yml -q
          env:
            - {name: AWS_NO_SIGN_REQUEST, value: "YES"}
            - {name: AWS_REGION, value: us-east-1}
            - {name: GDAL_DISABLE_READDIR_ON_OPEN, value: EMPTY_DIR}
            - {name: CPL_VSIL_CURL_ALLOWED_EXTENSIONS, value: .tif}
            - {name: GDAL_HTTP_MAX_RETRY, value: "5"}
            - {name: GDAL_HTTP_RETRY_DELAY, value: "2"}
          resources:
            requests: {cpu: "1", memory: 1Gi}
            limits: {memory: 2Gi}
          volumeMounts:
            - {name: data, mountPath: /data}
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: heatcover-data
