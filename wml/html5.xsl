<?xml version="1.0" encoding="UTF-8"?>
<!--
 Copyright (c) 2026 The LiveMail authors

 Permission to use, copy, modify, and distribute this software for any
 purpose with or without fee is hereby granted, provided that the above
 copyright notice and this permission notice appear in all copies.

 THE SOFTWARE IS PROVIDED "AS IS" AND THE AUTHOR DISCLAIMS ALL WARRANTIES
 WITH REGARD TO THIS SOFTWARE INCLUDING ALL IMPLIED WARRANTIES OF
 MERCHANTABILITY AND FITNESS. IN NO EVENT SHALL THE AUTHOR BE LIABLE FOR
 ANY SPECIAL, DIRECT, INDIRECT, OR CONSEQUENTIAL DAMAGES OR ANY DAMAGES
 WHATSOEVER RESULTING FROM LOSS OF USE, DATA OR PROFITS, WHETHER IN AN
 ACTION OF CONTRACT, NEGLIGENCE OR OTHER TORTIOUS ACTION, ARISING OUT OF
 OR IN CONNECTION WITH THE USE OR PERFORMANCE OF THIS SOFTWARE.

 Page documents (wml/README) to HTML5 pages for web browsers: the same
 pages as the phones get, plus e-mail sign-in, video, deleting, and
 making characters (the upload and the mask editor, wml/editor.js).
-->
<xsl:stylesheet version="1.0"
    xmlns:xsl="http://www.w3.org/1999/XSL/Transform">

<xsl:output method="html" encoding="UTF-8" indent="no"
    doctype-system="about:legacy-compat"/>

<xsl:strip-space elements="*"/>

<xsl:template name="url">
	<xsl:param name="path"/>
	<xsl:param name="query" select="''"/>
	<xsl:value-of select="concat(/page/@base, $path)"/>
	<xsl:if test="$query != '' or /page/@session">
		<xsl:text>?</xsl:text>
		<xsl:value-of select="$query"/>
		<xsl:if test="$query != '' and /page/@session">&amp;</xsl:if>
		<xsl:if test="/page/@session">
			<xsl:value-of select="concat('s=', /page/@session)"/>
		</xsl:if>
	</xsl:if>
</xsl:template>

<xsl:template name="link">
	<xsl:param name="path"/>
	<xsl:param name="query" select="''"/>
	<xsl:param name="label"/>
	<a>
		<xsl:attribute name="href">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="$path"/>
				<xsl:with-param name="query" select="$query"/>
			</xsl:call-template>
		</xsl:attribute>
		<xsl:value-of select="$label"/>
	</a>
</xsl:template>

<xsl:template name="title">
	<xsl:choose>
		<xsl:when test="/page/@name = 'home'">LiveMail</xsl:when>
		<xsl:when test="/page/@name = 'notice' and /page/@status &gt;= 400">Sorry</xsl:when>
		<xsl:when test="/page/@name = 'signin'">Sign in</xsl:when>
		<xsl:when test="/page/@name = 'signup'">Sign up</xsl:when>
		<xsl:when test="/page/@name = 'verify'">Your code</xsl:when>
		<xsl:when test="/page/@name = 'confirm'">Your address</xsl:when>
		<xsl:when test="/page/@name = 'characters'">Characters</xsl:when>
		<xsl:when test="/page/@name = 'compose'">New message</xsl:when>
		<xsl:when test="/page/@name = 'progress'">Sending</xsl:when>
		<xsl:when test="/page/@name = 'message' and
		    /page/message/@preview">Preview</xsl:when>
		<xsl:when test="/page/@name = 'message'">Message</xsl:when>
		<xsl:when test="/page/@name = 'inbox'">Inbox</xsl:when>
		<xsl:when test="/page/@name = 'outbox'">Sent</xsl:when>
		<xsl:when test="/page/@name = 'create'">New character</xsl:when>
		<xsl:when test="/page/@name = 'mask'">Place the points</xsl:when>
		<xsl:otherwise>LiveMail</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template match="/page">
	<html lang="en">
		<head>
			<meta name="viewport"
			    content="width=device-width, initial-scale=1"/>
			<title><xsl:call-template name="title"/></title>
			<xsl:if test="@name = 'progress' and message/@refresh">
				<!-- With scripts, progress.js waits on /p/TOKEN/wait. -->
				<noscript>
					<meta http-equiv="refresh">
						<xsl:attribute name="content">
							<xsl:value-of
							    select="concat(message/@refresh, ';url=')"/>
							<xsl:call-template name="url">
								<xsl:with-param name="path"
								    select="concat('/p/', message/@token)"/>
							</xsl:call-template>
						</xsl:attribute>
					</meta>
				</noscript>
				<script defer="defer">
					<xsl:attribute name="src">
						<xsl:call-template name="url">
							<xsl:with-param name="path" select="'/progress.js'"/>
						</xsl:call-template>
					</xsl:attribute>
				</script>
			</xsl:if>
			<link rel="stylesheet">
				<xsl:attribute name="href">
					<xsl:call-template name="url">
						<xsl:with-param name="path" select="'/livemail.css'"/>
					</xsl:call-template>
				</xsl:attribute>
			</link>
			<xsl:if test="@name = 'message' and message/model">
				<link rel="stylesheet">
					<xsl:attribute name="href">
						<xsl:call-template name="url">
							<xsl:with-param name="path" select="'/player.css'"/>
						</xsl:call-template>
					</xsl:attribute>
				</link>
			</xsl:if>
		</head>
		<body class="lm-page-{@name}">
			<header class="lm-top"><nav>
				<a class="lm-brand">
					<xsl:attribute name="href">
						<xsl:call-template name="url">
							<xsl:with-param name="path" select="'/'"/>
						</xsl:call-template>
					</xsl:attribute>
					<xsl:text>LiveMail</xsl:text>
				</a>
				<xsl:text> </xsl:text>
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/c'"/>
					<xsl:with-param name="label" select="'Characters'"/>
				</xsl:call-template>
				<xsl:if test="@user">
					<xsl:text> </xsl:text>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/inbox'"/>
						<xsl:with-param name="label" select="'Inbox'"/>
					</xsl:call-template>
					<xsl:text> </xsl:text>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/outbox'"/>
						<xsl:with-param name="label" select="'Sent'"/>
					</xsl:call-template>
				</xsl:if>
			</nav></header>
			<main>
				<h1><xsl:call-template name="title"/></h1>
				<xsl:apply-templates select="notice"/>
				<xsl:apply-templates select="." mode="body"/>
			</main>
		</body>
	</html>
</xsl:template>

<xsl:template match="notice">
	<p class="lm-notice"><strong role="alert"><xsl:value-of select="."/></strong></p>
</xsl:template>

<xsl:template name="action">
	<xsl:param name="path"/>
	<xsl:param name="query" select="''"/>
	<xsl:attribute name="action">
		<xsl:call-template name="url">
			<xsl:with-param name="path" select="$path"/>
			<xsl:with-param name="query" select="$query"/>
		</xsl:call-template>
	</xsl:attribute>
	<xsl:attribute name="method">post</xsl:attribute>
</xsl:template>

<xsl:template name="csrf">
	<xsl:if test="/page/@csrf">
		<input type="hidden" name="csrf" value="{/page/@csrf}"/>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'home']" mode="body">
	<p class="lm-hello">Talking faces for your phone.</p>
	<ul class="lm-menu">
		<li>
			<xsl:call-template name="link">
				<xsl:with-param name="path" select="'/c'"/>
				<xsl:with-param name="label" select="'Characters'"/>
			</xsl:call-template>
		</li>
		<xsl:choose>
			<xsl:when test="@user">
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/inbox'"/>
						<xsl:with-param name="label" select="'Inbox'"/>
					</xsl:call-template>
				</li>
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/outbox'"/>
						<xsl:with-param name="label" select="'Sent'"/>
					</xsl:call-template>
				</li>
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/create'"/>
						<xsl:with-param name="label"
						    select="'New character from a photo'"/>
					</xsl:call-template>
				</li>
			</xsl:when>
			<xsl:otherwise>
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/signin'"/>
						<xsl:with-param name="label" select="'Sign in'"/>
					</xsl:call-template>
				</li>
				<li>
					<xsl:call-template name="link">
						<xsl:with-param name="path" select="'/signup'"/>
						<xsl:with-param name="label" select="'Sign up'"/>
					</xsl:call-template>
				</li>
			</xsl:otherwise>
		</xsl:choose>
	</ul>
	<xsl:if test="@user">
		<form>
			<xsl:call-template name="action">
				<xsl:with-param name="path" select="'/signout'"/>
			</xsl:call-template>
			<p class="lm-who">
				<xsl:value-of select="@user"/>
				<xsl:text> </xsl:text>
				<xsl:call-template name="csrf"/>
				<button type="submit" class="lm-button lm-quiet">Sign out</button>
			</p>
		</form>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'signin' or @name = 'signup']"
    mode="body">
	<xsl:variable name="f" select="signin | signup"/>
	<form class="lm-form">
		<xsl:call-template name="action">
			<xsl:with-param name="path" select="concat('/', @name)"/>
		</xsl:call-template>
		<p>
			<label>E-mail<br/>
			<input type="email" name="email" maxlength="254"
			    autocomplete="email" value="{$f/@email}"/></label><br/>
			<label>Password<br/>
			<input type="password" name="password" maxlength="256">
				<xsl:attribute name="autocomplete">
					<xsl:choose>
						<xsl:when test="@name = 'signup'">new-password</xsl:when>
						<xsl:otherwise>current-password</xsl:otherwise>
					</xsl:choose>
				</xsl:attribute>
			</input></label><br/>
			<xsl:call-template name="csrf"/>
			<button type="submit"><xsl:call-template name="title"/></button>
		</p>
	</form>
	<p class="lm-or">Or with your phone number and PIN:</p>
	<form class="lm-form">
		<xsl:call-template name="action">
			<xsl:with-param name="path" select="concat('/', @name)"/>
		</xsl:call-template>
		<p>
			<label>Phone number<br/>
			<input type="tel" name="n" maxlength="16"
			    value="{$f/@msisdn}"/></label><br/>
			<label>PIN<br/>
			<input type="password" name="pin" maxlength="8"
			    inputmode="numeric"/></label><br/>
			<xsl:call-template name="csrf"/>
			<button type="submit"><xsl:call-template name="title"/></button>
		</p>
	</form>
	<p class="lm-aside">
		<xsl:choose>
			<xsl:when test="@name = 'signin'">
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/signup'"/>
					<xsl:with-param name="label" select="'New here? Sign up'"/>
				</xsl:call-template>
			</xsl:when>
			<xsl:otherwise>
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/signin'"/>
					<xsl:with-param name="label"
					    select="'Have an account? Sign in'"/>
				</xsl:call-template>
			</xsl:otherwise>
		</xsl:choose>
	</p>
</xsl:template>

<xsl:template match="page[@name = 'verify']" mode="body">
	<form class="lm-form">
		<xsl:call-template name="action">
			<xsl:with-param name="path" select="'/verify'"/>
			<xsl:with-param name="query" select="concat('n=', verify/@q)"/>
		</xsl:call-template>
		<p>
			<xsl:text>We sent a code to </xsl:text>
			<xsl:value-of select="verify/@msisdn"/>
			<xsl:text>.</xsl:text><br/>
			<label>Code:<br/>
			<input type="text" name="code" maxlength="8"
			    inputmode="numeric" autocomplete="one-time-code"/></label><br/>
			<xsl:call-template name="csrf"/>
			<button type="submit">Confirm</button>
		</p>
	</form>
</xsl:template>

<xsl:template match="page[@name = 'confirm']" mode="body">
	<form class="lm-form">
		<xsl:call-template name="action">
			<xsl:with-param name="path" select="'/confirm'"/>
		</xsl:call-template>
		<p>
			<xsl:text>To prove this address, type the password you </xsl:text>
			<xsl:text>chose when you signed up with it (the sign-up </xsl:text>
			<xsl:text>that sent this link).</xsl:text><br/>
			<input type="hidden" name="t" value="{confirm/@t}"/>
			<label>Password<br/>
			<input type="password" name="password" maxlength="256"
			    autocomplete="current-password"/></label><br/>
			<xsl:call-template name="csrf"/>
			<button type="submit">Prove my address</button>
		</p>
	</form>
</xsl:template>

<xsl:template name="thumb">
	<img alt="">
		<xsl:attribute name="src">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="concat('/c/',
				    @id, '/preview.', @thumb)"/>
			</xsl:call-template>
		</xsl:attribute>
	</img>
</xsl:template>

<xsl:template match="page[@name = 'characters']" mode="body">
	<xsl:if test="/page/@user">
		<p class="lm-new">
			<a class="lm-button">
				<xsl:attribute name="href">
					<xsl:call-template name="url">
						<xsl:with-param name="path" select="'/create'"/>
					</xsl:call-template>
				</xsl:attribute>
				<xsl:text>New character from a photo</xsl:text>
			</a>
		</p>
	</xsl:if>
	<xsl:choose>
		<xsl:when test="list/character">
			<ul class="lm-gallery">
				<xsl:for-each select="list/character">
					<li>
						<a class="lm-pick">
							<xsl:attribute name="href">
								<xsl:call-template name="url">
									<xsl:with-param name="path"
									    select="'/compose'"/>
									<xsl:with-param name="query"
									    select="concat('c=', @id)"/>
								</xsl:call-template>
							</xsl:attribute>
							<xsl:choose>
								<xsl:when test="@thumb">
									<xsl:call-template name="thumb"/>
								</xsl:when>
								<xsl:otherwise>
									<span class="lm-noface">&#9786;</span>
								</xsl:otherwise>
							</xsl:choose>
							<span class="lm-name"><xsl:value-of select="@name"/></span>
							<span class="lm-send">Send a message</span>
						</a>
						<xsl:if test="@public = '0'">
							<span class="lm-tag">Private</span>
						</xsl:if>
						<xsl:if test="@own = '1'">
							<xsl:text> </xsl:text>
							<xsl:call-template name="delete">
								<xsl:with-param name="path"
								    select="concat('/c/', @id, '/delete')"/>
							</xsl:call-template>
						</xsl:if>
					</li>
				</xsl:for-each>
			</ul>
		</xsl:when>
		<xsl:otherwise><p class="lm-empty">No characters yet.</p></xsl:otherwise>
	</xsl:choose>
	<xsl:call-template name="pager"/>
</xsl:template>

<xsl:template name="delete">
	<xsl:param name="path"/>
	<form class="inline">
		<xsl:call-template name="action">
			<xsl:with-param name="path" select="$path"/>
		</xsl:call-template>
		<xsl:call-template name="csrf"/>
		<button type="submit">Delete</button>
	</form>
</xsl:template>

<xsl:template name="pager">
	<xsl:if test="list/@next or list/@prev">
		<p class="lm-pager">
			<xsl:if test="list/@prev">
				<xsl:call-template name="link">
					<xsl:with-param name="path"
					    select="concat('/', /page/@path)"/>
					<xsl:with-param name="query"
					    select="concat('o=', list/@prev)"/>
					<xsl:with-param name="label" select="'Previous'"/>
				</xsl:call-template>
				<xsl:text> </xsl:text>
			</xsl:if>
			<xsl:if test="list/@next">
				<xsl:call-template name="link">
					<xsl:with-param name="path"
					    select="concat('/', /page/@path)"/>
					<xsl:with-param name="query"
					    select="concat('o=', list/@next)"/>
					<xsl:with-param name="label" select="'More'"/>
				</xsl:call-template>
			</xsl:if>
		</p>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'compose']" mode="body">
	<xsl:choose>
		<xsl:when test="compose/character">
			<xsl:variable name="c" select="compose/character"/>
			<form class="lm-form lm-compose">
				<xsl:call-template name="action">
					<xsl:with-param name="path" select="'/send'"/>
					<xsl:with-param name="query"
					    select="concat('c=', $c/@id)"/>
				</xsl:call-template>
				<div class="lm-chosen">
					<xsl:for-each select="$c[@thumb]">
						<xsl:call-template name="thumb"/>
					</xsl:for-each>
					<span class="lm-name"><xsl:value-of select="$c/@name"/></span>
				</div>
				<p>
					<xsl:text>To (phone or e-mail):</xsl:text><br/>
					<input type="text" name="to" maxlength="254"
					    value="{compose/@to}"/><br/>
					<xsl:text>Text:</xsl:text><br/>
					<textarea name="text" rows="4" cols="40" maxlength="1000"
					    required="required">
						<xsl:value-of select="compose/@text"/>
					</textarea><br/>
					<label for="lm-voice">Voice:</label><br/>
					<select id="lm-voice" name="voice">
						<option value="">The usual voice</option>
						<xsl:for-each select="compose/voice">
							<option value="{@id}">
								<xsl:if test="@id = ../@voice">
									<xsl:attribute name="selected">selected</xsl:attribute>
								</xsl:if>
								<xsl:value-of select="@label"/>
							</option>
						</xsl:for-each>
					</select><br/>
					<xsl:call-template name="csrf"/>
					<button type="submit">Send</button>
					<xsl:text> </xsl:text>
					<button type="submit" name="preview" value="1"
					    class="lm-preview">Preview</button>
				</p>
			</form>
		</xsl:when>
		<xsl:when test="not(/page/@user)">
			<p>
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/signin'"/>
					<xsl:with-param name="label" select="'Sign in'"/>
				</xsl:call-template>
			</p>
		</xsl:when>
		<xsl:otherwise>
			<p>
				<xsl:text>Pick a character first: </xsl:text>
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/c'"/>
					<xsl:with-param name="label" select="'Characters'"/>
				</xsl:call-template>
			</p>
		</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template name="state">
	<xsl:param name="m"/>
	<xsl:choose>
		<xsl:when test="$m/@state = 'queued'">Waiting</xsl:when>
		<xsl:when test="$m/@state = 'rendering'">
			<xsl:value-of select="concat('Rendering ',
			    $m/@progress, '%')"/>
		</xsl:when>
		<xsl:when test="$m/@state = 'ready'">Ready</xsl:when>
		<xsl:otherwise>Failed</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<xsl:template match="page[@name = 'progress']" mode="body">
	<p id="lm-progress" data-state="{message/@state}"
	    data-progress="{message/@progress}">
		<xsl:if test="message/@refresh">
			<xsl:attribute name="data-wait">
				<xsl:call-template name="url">
					<xsl:with-param name="path"
					    select="concat('/p/', message/@token, '/wait')"/>
				</xsl:call-template>
			</xsl:attribute>
			<xsl:attribute name="data-message">
				<xsl:call-template name="url">
					<xsl:with-param name="path"
					    select="concat('/m/', message/@token)"/>
				</xsl:call-template>
			</xsl:attribute>
		</xsl:if>
		<xsl:call-template name="state">
			<xsl:with-param name="m" select="message"/>
		</xsl:call-template>
		<xsl:if test="message/@reason != ''">
			<br/><xsl:value-of select="message/@reason"/>
		</xsl:if>
	</p>
	<xsl:if test="message/@refresh">
		<p><progress id="lm-bar" max="100" value="{message/@progress}">
			<xsl:value-of select="concat(message/@progress, '%')"/>
		</progress></p>
	</xsl:if>
	<p class="lm-next">
		<a class="lm-button">
			<xsl:attribute name="href">
				<xsl:call-template name="url">
					<xsl:with-param name="path"
					    select="concat('/m/', message/@token)"/>
				</xsl:call-template>
			</xsl:attribute>
			<xsl:text>View message</xsl:text>
		</a>
	</p>
</xsl:template>

<xsl:template match="page[@name = 'message']" mode="body">
	<xsl:variable name="m" select="message"/>
	<xsl:variable name="u" select="concat(/page/@base, '/m/', $m/@token)"/>
	<article class="lm-card lm-message">
	<figure class="lm-face">
		<xsl:choose>
			<!--
			 The face with its sound: the MP4 (H.264 + AAC) with the GIF
			 as its poster, and inside it for browsers without MP4.
			 Not muted, so not autoplayed (browsers start sound only
			 after a gesture): its controls are that gesture.
			-->
			<xsl:when test="$m/media[@kind = 'mp4']">
				<video class="lm-video lm-face" controls="controls"
				    playsinline="playsinline" preload="metadata"
				    src="{$u}.mp4">
					<xsl:if test="$m/media[@kind = 'gif']">
						<xsl:attribute name="poster">
							<xsl:value-of select="concat($u, '.gif')"/>
						</xsl:attribute>
						<img class="lm-face" alt="{$m/@character}"
						    src="{$u}.gif"/>
					</xsl:if>
				</video>
			</xsl:when>
			<xsl:when test="$m/media[@kind = 'gif']">
				<img class="lm-face" alt="{$m/@character}" src="{$u}.gif"/>
			</xsl:when>
			<xsl:otherwise>
				<p>
					<xsl:value-of select="concat($m/@character, ': ')"/>
					<xsl:call-template name="state">
						<xsl:with-param name="m" select="$m"/>
					</xsl:call-template>
				</p>
			</xsl:otherwise>
		</xsl:choose>
		<figcaption><xsl:value-of select="$m/text"/></figcaption>
	</figure>
	<xsl:if test="$m/@preview">
		<xsl:call-template name="preview">
			<xsl:with-param name="m" select="$m"/>
		</xsl:call-template>
	</xsl:if>
	<xsl:if test="$m/model and $m/fba">
		<xsl:call-template name="player">
			<xsl:with-param name="m" select="$m"/>
		</xsl:call-template>
	</xsl:if>
	<!-- A preview is not sent yet: nothing to reply to or pass on. -->
	<xsl:if test="not($m/@preview)">
		<xsl:call-template name="reply">
			<xsl:with-param name="m" select="$m"/>
			<xsl:with-param name="u" select="$u"/>
		</xsl:call-template>
	</xsl:if>
	<xsl:if test="$m/media[@kind = '3gp' or @kind = 'mp4' or
	    @kind = 'wav']">
		<p class="lm-files">
			<xsl:for-each select="$m/media[@kind = 'mp4' or
			    @kind = '3gp' or @kind = 'wav']">
				<xsl:if test="position() > 1">
					<xsl:text> </xsl:text>
				</xsl:if>
				<a href="{$u}.{@kind}" download="">
					<xsl:choose>
						<xsl:when test="@kind = 'mp4'">MP4</xsl:when>
						<xsl:when test="@kind = '3gp'">3GP</xsl:when>
						<xsl:otherwise>Sound (WAV)</xsl:otherwise>
					</xsl:choose>
				</a>
			</xsl:for-each>
		</p>
	</xsl:if>
	</article>
	<xsl:if test="$m/delivery">
		<h2>Deliveries</h2>
		<ul class="lm-deliveries">
			<xsl:for-each select="$m/delivery">
				<li class="lm-delivery lm-{@state}">
					<xsl:call-template name="delivery">
						<xsl:with-param name="to" select="1"/>
					</xsl:call-template>
				</li>
			</xsl:for-each>
		</ul>
	</xsl:if>
</xsl:template>

<!--
 Under the card: send one back (with the same face where the viewer may
 use it) and pass the message's address on, by mail, SMS or by hand.
-->
<xsl:template name="reply">
	<xsl:param name="m"/>
	<xsl:param name="u"/>
	<p class="lm-actions">
		<a class="lm-button lm-reply">
			<xsl:attribute name="href">
				<xsl:choose>
					<xsl:when test="$m/@cid">
						<xsl:call-template name="url">
							<xsl:with-param name="path" select="'/compose'"/>
							<xsl:with-param name="query"
							    select="concat('c=', $m/@cid)"/>
						</xsl:call-template>
					</xsl:when>
					<xsl:otherwise>
						<xsl:call-template name="url">
							<xsl:with-param name="path" select="'/c'"/>
						</xsl:call-template>
					</xsl:otherwise>
				</xsl:choose>
			</xsl:attribute>
			<xsl:text>Reply</xsl:text>
		</a>
	</p>
	<p class="lm-share">
		<span>Share it:</span>
		<xsl:text> </xsl:text>
		<a class="lm-button lm-quiet lm-share-mail"
		    href="mailto:?subject=A%20talking%20message%20for%20you&amp;body={$u}">
			<xsl:text>E-mail</xsl:text>
		</a>
		<xsl:text> </xsl:text>
		<a class="lm-button lm-quiet lm-share-sms" href="sms:?body={$u}">
			<xsl:text>SMS</xsl:text>
		</a>
		<xsl:text> </xsl:text>
		<label>or copy its address
		<input type="url" readonly="readonly" value="{$u}"/></label>
	</p>
</xsl:template>

<!--
 A preview (livemail-wapd(8), PREVIEW): not sent yet, seen by its
 sender only; Send delivers what is shown, Edit goes back to compose.
-->
<xsl:template name="preview">
	<xsl:param name="m"/>
	<section class="lm-preview-actions">
		<p class="lm-preview-note">
			<xsl:value-of select="concat('Not sent yet. To ', $m/@to,
			    ', voice ', $m/@voice, '.')"/>
		</p>
		<form class="inline lm-preview-send">
			<xsl:call-template name="action">
				<xsl:with-param name="path"
				    select="concat('/m/', $m/@token, '/send')"/>
			</xsl:call-template>
			<xsl:call-template name="csrf"/>
			<button type="submit">Send</button>
		</form>
		<xsl:text> </xsl:text>
		<xsl:call-template name="link">
			<xsl:with-param name="path"
			    select="concat('/m/', $m/@token, '/edit')"/>
			<xsl:with-param name="label" select="'Edit'"/>
		</xsl:call-template>
	</section>
</xsl:template>

<!--
 The 3D player (wml/player.js, which needs WebGL and scripts): the button
 opens it in place of the video; the model, the FAP stream and the
 speech come as data attributes. Without scripts the button stays hidden.
-->
<xsl:template name="player">
	<xsl:param name="m"/>
	<div class="lm-3d" data-model="{concat(/page/@base, $m/model/@href)}"
	    data-fba="{concat(/page/@base, $m/fba/@href)}">
		<xsl:for-each select="$m/speech">
			<xsl:choose>
				<xsl:when test="starts-with(@type, 'audio/ogg')">
					<xsl:attribute name="data-ogg">
						<xsl:value-of select="concat(/page/@base, @href)"/>
					</xsl:attribute>
				</xsl:when>
				<xsl:when test="starts-with(@type, 'audio/mp4')">
					<xsl:attribute name="data-m4a">
						<xsl:value-of select="concat(/page/@base, @href)"/>
					</xsl:attribute>
				</xsl:when>
			</xsl:choose>
		</xsl:for-each>
		<button type="button" class="lm-3d-open" hidden="hidden">
			<xsl:text>Turn the head (3D)</xsl:text>
		</button>
	</div>
	<script defer="defer">
		<xsl:attribute name="src">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="'/fba.js'"/>
			</xsl:call-template>
		</xsl:attribute>
	</script>
	<script defer="defer">
		<xsl:attribute name="src">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="'/player.js'"/>
			</xsl:call-template>
		</xsl:attribute>
	</script>
</xsl:template>

<!-- A delivery of a message (its sender sees them): channel and state. -->
<xsl:template name="delivery">
	<xsl:param name="to" select="0"/>
	<xsl:choose>
		<xsl:when test="@channel = 'sms'">SMS</xsl:when>
		<xsl:when test="@channel = 'wappush'">WAP Push</xsl:when>
		<xsl:when test="@channel = 'mms'">MMS</xsl:when>
		<xsl:when test="@channel = 'email'">E-mail</xsl:when>
		<xsl:when test="@channel = 'link'">Link</xsl:when>
		<xsl:otherwise><xsl:value-of select="@channel"/></xsl:otherwise>
	</xsl:choose>
	<xsl:if test="$to and @address != ''">
		<xsl:value-of select="concat(' to ', @address)"/>
	</xsl:if>
	<xsl:text>: </xsl:text>
	<xsl:choose>
		<xsl:when test="@state = 'waiting' and @attempts &gt; 0">
			<xsl:value-of select="concat('Waiting, ', @attempts,
			    ' tries')"/>
		</xsl:when>
		<xsl:when test="@state = 'waiting'">Waiting</xsl:when>
		<xsl:when test="@state = 'sending'">Sending</xsl:when>
		<xsl:when test="@state = 'sent'">Sent</xsl:when>
		<xsl:when test="@state = 'delivered'">Delivered</xsl:when>
		<xsl:when test="@state = 'failed'">Failed</xsl:when>
		<xsl:otherwise><xsl:value-of select="@state"/></xsl:otherwise>
	</xsl:choose>
	<xsl:if test="@reason != ''">
		<xsl:value-of select="concat(' (', @reason, ')')"/>
	</xsl:if>
</xsl:template>

<xsl:template match="page[@name = 'inbox' or @name = 'outbox']"
    mode="body">
	<xsl:choose>
		<xsl:when test="list/message">
			<ul class="lm-box">
				<xsl:for-each select="list/message">
					<li>
						<xsl:call-template name="link">
							<xsl:with-param name="path"
							    select="concat('/m/', @token)"/>
							<xsl:with-param name="label"
							    select="concat(@character, ': ',
							    @excerpt)"/>
						</xsl:call-template>
						<xsl:if test="@to">
							<span class="lm-to">
								<xsl:value-of select="concat(' (', @to, ')')"/>
							</span>
						</xsl:if>
						<xsl:for-each select="delivery">
							<xsl:text> </xsl:text>
							<span class="lm-delivery lm-{@state}">
								<xsl:call-template name="delivery"/>
							</span>
						</xsl:for-each>
						<xsl:if test="/page/@name = 'outbox'">
							<xsl:text> </xsl:text>
							<xsl:call-template name="delete">
								<xsl:with-param name="path"
								    select="concat('/m/', @token,
								    '/delete')"/>
							</xsl:call-template>
						</xsl:if>
					</li>
				</xsl:for-each>
			</ul>
		</xsl:when>
		<xsl:otherwise><p class="lm-empty">No messages.</p></xsl:otherwise>
	</xsl:choose>
	<xsl:call-template name="pager"/>
</xsl:template>

<xsl:template match="page[@name = 'create']" mode="body">
	<xsl:choose>
		<xsl:when test="/page/@user">
			<form class="lm-form" enctype="multipart/form-data">
				<xsl:call-template name="action">
					<xsl:with-param name="path" select="'/create'"/>
				</xsl:call-template>
				<p>
					<label>Name<br/>
					<input type="text" name="name" maxlength="63"
					    required="required" value="{create/@name}"/></label><br/>
					<label>
						<xsl:value-of select="concat('A photo of a face ',
						    'looking at the camera (JPEG, PNG, GIF, WebP or ',
						    'BMP; ', create/@max, ' at most)')"/>
						<br/>
						<input type="file" name="photo" required="required"
						    accept="image/jpeg,image/png,image/gif,image/webp,image/bmp"/>
					</label><br/>
					<label>
						<input type="checkbox" name="public" value="1">
							<xsl:if test="create/@public = '1'">
								<xsl:attribute name="checked">checked</xsl:attribute>
							</xsl:if>
						</input>
						<xsl:text> Anyone may send messages with it</xsl:text>
					</label><br/>
					<label for="lm-create-voice">Its voice:</label><br/>
					<select id="lm-create-voice" name="voice">
						<option value="">The usual voice</option>
						<xsl:for-each select="create/voice">
							<option value="{@id}">
								<xsl:if test="@id = ../@voice">
									<xsl:attribute name="selected">selected</xsl:attribute>
								</xsl:if>
								<xsl:value-of select="@label"/>
							</option>
						</xsl:for-each>
					</select><br/>
					<xsl:call-template name="csrf"/>
					<button type="submit">Upload</button>
				</p>
			</form>
			<p class="lm-aside">Next you place 26 points on the face. The photo is kept
			without its camera and location data.</p>
		</xsl:when>
		<xsl:otherwise>
			<p>
				<xsl:call-template name="link">
					<xsl:with-param name="path" select="'/signin'"/>
					<xsl:with-param name="label" select="'Sign in'"/>
				</xsl:call-template>
			</p>
		</xsl:otherwise>
	</xsl:choose>
</xsl:template>

<!--
 The mask editor: the photo and the 26 points in an SVG whose user units
 are the photo's pixels, so the handles' positions are the mask. Without
 scripts the points can be typed in the text; with wml/editor.js they
 are dragged, and the text follows.
-->
<xsl:template match="page[@name = 'mask']" mode="body">
	<xsl:variable name="m" select="mask"/>
	<xsl:variable name="r" select="number($m/@r)"/>
	<p>
		<xsl:choose>
			<xsl:when test="$m/@detected = '1'">We found the face and
			placed the 26 points on it.</xsl:when>
			<xsl:otherwise>No face found, place the points: they start
			as a generic face in the middle of the photo.</xsl:otherwise>
		</xsl:choose>
		<xsl:value-of select="concat(' Drag each point to its place on ',
		    $m/@name, '&#8217;s face. Left and right are the face&#8217;s ',
		    'own: its left eye is on your right.')"/>
	</p>
	<form id="lm-mask-form">
		<xsl:call-template name="action">
			<xsl:with-param name="path" select="concat('/create/', $m/@token)"/>
		</xsl:call-template>
		<svg id="lm-mask" viewBox="0 0 {$m/photo/@w} {$m/photo/@h}"
		    data-w="{$m/photo/@w}" data-h="{$m/photo/@h}" data-r="{$r}"
		    role="application" aria-label="The photo with its 26 points">
			<image x="0" y="0" width="{$m/photo/@w}" height="{$m/photo/@h}"
			    preserveAspectRatio="none">
				<xsl:attribute name="href">
					<xsl:call-template name="url">
						<xsl:with-param name="path"
						    select="concat('/create/', $m/@token, '/photo')"/>
					</xsl:call-template>
				</xsl:attribute>
			</image>
			<xsl:for-each select="$m/point">
				<g class="lm-pt lm-{@side}" data-fdp="{@id}" data-name="{@name}"
				    transform="translate({@x} {@y})" tabindex="0">
					<title><xsl:value-of select="concat(@id, ' ', @name)"/></title>
					<circle r="{$r}"/>
					<text x="{format-number($r * 1.3, '0.##')}"
					    y="{format-number($r * -0.4, '0.##')}"
					    font-size="{format-number($r * 2.2, '0.##')}">
						<xsl:value-of select="@id"/>
					</text>
				</g>
			</xsl:for-each>
		</svg>
		<p id="lm-mask-status" aria-live="polite">Pick a point to see its
		name; drag it, or move it with the arrow keys.</p>
		<p><button type="button" id="lm-zoom" hidden="hidden">Whole
		photo</button></p>
		<details>
			<summary>The points as text (FDP X Y, in pixels)</summary>
			<textarea id="lm-mask-text" name="mask" rows="30" cols="56"
			    spellcheck="false"><xsl:value-of select="$m/text"/></textarea>
		</details>
		<p>
			<xsl:call-template name="csrf"/>
			<button type="submit">Make the character</button>
		</p>
	</form>
	<h2>The points</h2>
	<ol class="lm-legend">
		<xsl:for-each select="$m/point">
			<li class="lm-{@side}">
				<b><xsl:value-of select="@id"/></b>
				<xsl:value-of select="concat(' ', @name)"/>
			</li>
		</xsl:for-each>
	</ol>
	<script>
		<xsl:attribute name="src">
			<xsl:call-template name="url">
				<xsl:with-param name="path" select="'/editor.js'"/>
			</xsl:call-template>
		</xsl:attribute>
	</script>
</xsl:template>

<!-- A notice page: the way on from where it went wrong. -->
<xsl:template match="page[@name = 'notice']" mode="body">
	<p class="lm-next">
		<a class="lm-button">
			<xsl:attribute name="href">
				<xsl:call-template name="url">
					<xsl:with-param name="path" select="'/'"/>
				</xsl:call-template>
			</xsl:attribute>
			<xsl:text>Home</xsl:text>
		</a>
		<xsl:text> </xsl:text>
		<a class="lm-button lm-quiet">
			<xsl:attribute name="href">
				<xsl:call-template name="url">
					<xsl:with-param name="path" select="'/c'"/>
				</xsl:call-template>
			</xsl:attribute>
			<xsl:text>Characters</xsl:text>
		</a>
	</p>
</xsl:template>

<xsl:template match="page" mode="body"/>

</xsl:stylesheet>
