# render/: livemail-renderd(8), the render pool.
sbin_PROGRAMS += livemail-renderd
livemail_renderd_SOURCES = render/renderd.c render/job.h render/worker.h \
	render/worker.c render/job.c
