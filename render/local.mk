# render/: livemail-renderd(8), the render pool.
sbin_PROGRAMS += livemail-renderd
livemail_renderd_SOURCES = render/renderd.c render/renderd.h \
	render/worker.c render/job.c
